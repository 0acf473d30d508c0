"""Progress bars: on a terminal for long work, never under --json or when the output is not a
terminal (driven in a pseudo-terminal)."""
import subprocess
import sys

import pytest

pexpect = pytest.importorskip("pexpect")

SWEEP = """
[sweep]
model = "analytic"
[grid]
mass_kg = {start = 40000, stop = 68000, num = 30}
"""


def _in_pty(args: list[str], cwd) -> str:
    child = pexpect.spawn(sys.executable, ["-m", "brake_model", *args], cwd=str(cwd), timeout=300,
                          encoding="utf-8", dimensions=(40, 120))
    child.expect(pexpect.EOF)
    child.close()
    assert child.exitstatus == 0, child.before
    return child.before


@pytest.mark.slow
@pytest.mark.parametrize("command", ["sweep", "validate"])
def test_progress_bar_on_a_terminal_only(tmp_path, command):
    (tmp_path / "s.toml").write_text(SWEEP)
    argv = {"sweep": ["sweep", "s.toml", "--workers", "1", "--out", "res"],
            "validate": ["validate", "--quick", "--only", "table3,fig04", "--out", "val"]}[command]
    shown = _in_pty(argv, tmp_path)
    total = {"sweep": "/30 [", "validate": "/2 ["}[command]        # the cases, the figure scripts run
    assert "%|" in shown and total in shown
    if command == "sweep":      # (--json silences the bar; one quick validation less to wait for)
        quiet = _in_pty(argv[:-1] + [argv[-1] + "2", "--json"], tmp_path)
        assert "%|" not in quiet
    piped = subprocess.run([sys.executable, "-m", "brake_model", *argv[:-1], argv[-1] + "3"], cwd=tmp_path,
                           capture_output=True, text=True, timeout=300)
    assert piped.returncode == 0 and "%|" not in piped.stderr + piped.stdout
