"""The pictures of a stop: an RTO, a landing or a dynamic stop (speeds, heat-stack temperatures,
braking forces, the heat soak after it), each axis with its quantity and unit, the events marked
(engine failure, V1, brakes on, the stop), the heat-stack limit and the fuse plug's melt drawn, the
case and the physics set in the title. Brakes whose temperatures agree are one line, and the
legend says so. :func:`stop_figure` takes a Result of the public API (its history, soak history
and summary)."""
from __future__ import annotations

from typing import Any

from brake_model.units import KT

#: how close [C] a gear's brakes must stay to be drawn as one line
AGREE_C = 0.1


def _event_times(h: Any, s: dict[str, Any]) -> list[tuple[float, str, str]]:
    """(time [s], label, line style) of the events: those the summary gives (the engine failure,
    V1, brakes on, the stop), else brakes on and the stop as the history shows them (a landing:
    the first braking force, the last step)."""
    marks = [("engine_failure_time_s", "engine failure", ":"), ("v1_time_s", "V1", "--"),
             ("brakes_on_time_s", "brakes on", "-."), ("stop_end_time_s", "stop", "-")]
    out = [(float(s[k]), label, ls) for k, label, ls in marks if s.get(k) is not None]
    if not any(label == "brakes on" for _, label, _ in out):
        forces = [c for c in h.columns if c.startswith("braking_force_") and c.endswith("_n")]
        if forces:
            total = h[forces].sum(axis=1)
            on = h.loc[total > 0.02 * float(total.max()), "time_s"]
            if len(on):
                out.append((float(on.iloc[0]), "brakes on", "-."))
    if not any(label == "stop" for _, label, _ in out):
        out.append((float(h["time_s"].iloc[-1]), "stop", "-"))
    return sorted(out)


def _events(ax: Any, events: list[tuple[float, str, str]]) -> None:
    """Vertical markers at the events, their labels staggered where two lie close."""
    span = max(t for t, _, _ in events) or 1.0
    last, level = -1e9, 0
    for t, label, ls in events:
        level = level + 1 if t - last < 0.04 * span else 0
        last = t
        ax.axvline(t, color="0.35", ls=ls, lw=0.9)
        ax.annotate(label, (t, 1.0 - 0.28 * (level % 3)), xycoords=("data", "axes fraction"), rotation=90,
                    va="top", ha="right", fontsize=7, color="0.3")


def _force_lines(ax: Any, h: Any) -> None:
    """Each gear's braking force; one line when the gears agree within 1 % of the largest."""
    cols = [c for c in h.columns if c.startswith("braking_force_") and c.endswith("_n")]
    if not cols:
        return
    spread = float((h[cols].max(axis=1) - h[cols].min(axis=1)).max())
    if len(cols) > 1 and spread <= 0.01 * float(h[cols].abs().max().max()):
        ax.plot(h["time_s"], h[cols[0]] / 1e3, color="C0", label=f"each of the {len(cols)} gears (they agree within "
                f"{spread / 1e3:.2g} kN)")
        return
    for i, c in enumerate(cols):
        ax.plot(h["time_s"], h[c] / 1e3, color=f"C{i}", label=_force_label(c[len("braking_force_"):-2]))


def _force_label(name: str) -> str:
    """A braking-force column's legend: a JSBSim gear's name; the point-mass model's total (no
    name) and its wheel groups (numbered)."""
    if not name:
        return "all braked wheels"
    return f"braked wheel group {name}" if name.isdigit() else f"{name} gear"


def _brake_lines(ax: Any, h: Any) -> None:
    """The heat stacks' temperatures: one line per gear when its brakes agree within AGREE_C, one
    line for all when every brake does, else a line per brake."""
    temps = [c for c in h.columns if c.startswith("brake_temp_") and c.endswith("_c")]
    if not temps:
        return
    spread = float((h[temps].max(axis=1) - h[temps].min(axis=1)).max())
    if len(temps) == 1:          # the point-mass model's brakes, alike
        ax.plot(h["time_s"], h[temps[0]], color="C3", label="each brake (alike in the point-mass model)")
        return
    if spread < AGREE_C:
        ax.plot(h["time_s"], h[temps[0]], color="C3", label=f"all {len(temps)} brakes (they agree within {spread:.2g} C)")
        return
    by_gear: dict[str, list[str]] = {}
    for k in temps:
        by_gear.setdefault(k[len("brake_temp_"):-2].rstrip("0123456789"), []).append(k)
    for i, (gear, cols) in enumerate(by_gear.items()):
        if float((h[cols].max(axis=1) - h[cols].min(axis=1)).max()) < AGREE_C:
            ax.plot(h["time_s"], h[cols[0]], color=f"C{i}", label=f"{gear} gear: its {len(cols)} brakes agree")
            continue
        for j, k in enumerate(cols):
            ax.plot(h["time_s"], h[k], color=f"C{i}", ls=("-", "--", ":", "-.")[j % 4], label=k[len("brake_temp_"):-2])


def _soak_panel(ax: Any, soak: Any, melt_c: float | None) -> None:
    """The heat soak after the stop in minutes: stack, wheel, fuse plug, indicated; the melt line."""
    for c, label in (("stack_temp_c", "heat stack"), ("housing_temp_c", "torque tube / housing"),
                     ("wheel_temp_c", "wheel"), ("fuse_plug_temp_c", "fuse plug"),
                     ("indicated_temp_c", "indicated (the sensor)")):
        if c in soak:
            ax.plot(soak["time_after_stop_min"], soak[c], label=label)
    if melt_c is not None:
        ax.axhline(melt_c, color="k", ls="--", lw=0.8, label=f"fuse plug melts ({melt_c:.0f} C)")
    ax.set(xlabel="time after the stop [min]", ylabel="temperature [C]")
    ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.01, 0.5))


#: the inputs a picture's title names, with their unit as the flag states it
_CASE = (("mass_kg", "{:g} kg"), ("v1_kcas", "V1 {:g} KCAS"), ("vef_kcas", "VEF {:g} KCAS"),
         ("start_speed_kcas", "from {:g} KCAS"), ("touchdown_kias", "touchdown {:g} KIAS"),
         ("brakes_on_gs_kt", "brakes on at {:g} kt"), ("braking", "{}"), ("surface", "{}"),
         ("pressure_altitude_ft", "{:g} ft"), ("oat_c", "OAT {:g} C"), ("wind_kt", "wind {:+g} kt"),
         ("slope_pct", "slope {:+g} %"), ("wear", "wear {:g}"), ("brake_temp_c", "brakes {:g} C"))


def case_text(inputs: dict[str, Any]) -> str:
    """The case a picture shows, from its Result's inputs: "60000 kg, V1 140 KCAS, ..." (a zero
    wind, slope, wear or altitude left out)."""
    parts = []
    for key, fmt in _CASE:
        v = inputs.get(key)
        if v is None or (key in ("wind_kt", "slope_pct", "wear", "pressure_altitude_ft") and v == 0):
            continue
        if key == "reverse_thrust":
            continue
        parts.append(fmt.format(v))
    if inputs.get("reverse_thrust"):
        parts.append("reverse thrust")
    return ", ".join(parts)


def stop_figure(result: Any, limit_c: float | None = None) -> Any:
    """The picture of a stop's Result (``rto``, ``landing`` or ``stop --model dynamic``): speeds,
    heat stacks (with ``limit_c``, the heat-stack limit [C]), braking forces, and the heat soak
    when the Result has it."""
    from matplotlib.figure import Figure
    h, s, soak = result.history, result.summary, result.soak_history
    panels = 4 if soak is not None else 3
    fig = Figure(figsize=(9.5, 2.6 * panels + 0.6))
    ax = fig.subplots(panels, 1)
    speed = h["ground_speed_mps"] / KT
    ax[0].plot(h["time_s"], speed, label="ground speed")
    if "cas_mps" in h:
        ax[0].plot(h["time_s"], h["cas_mps"] / KT, label="calibrated airspeed")
    ax[0].set_ylabel("speed [kt]")
    _brake_lines(ax[1], h)
    if limit_c is not None:
        ax[1].axhline(limit_c, color="k", ls="--", lw=0.8, label=f"heat-stack limit ({limit_c:.0f} C)")
    ax[1].set_ylabel("heat-stack temperature [C]")
    _force_lines(ax[2], h)
    ax[2].set_ylabel("braking force [kN]")
    start = ("brake release" if s.get("accelerate_stop_distance_m") is not None else
             "the touchdown" if s.get("touchdown_kias") is not None else "brakes on")
    events = _event_times(h, s)
    for a in ax[:3]:
        _events(a, events)
        a.set_xlabel(f"time from {start} [s]")
        a.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.01, 0.5))
    if soak is not None:
        _soak_panel(ax[3], soak, s.get("fuse_plug_melt_c"))
    for a in ax:
        a.grid(True, alpha=0.3)
    case = case_text(getattr(result, "inputs", {}) or {})
    fig.suptitle(f"{result.title}\n{case}; {s.get('physics', '')} physics", fontsize=10)
    fig.tight_layout()
    return fig


def turnaround_figure(result: Any) -> Any:
    """The picture of a turnaround's Result: the heat stack through the whole sequence (and, on the
    heat network, the housing, wheel, fuse plug and sensor), the takeoff limit on what it judges,
    and the events' starts."""
    from matplotlib.figure import Figure
    h, s = result.history, result.summary
    fig = Figure(figsize=(10.0, 4.6))
    ax = fig.subplots(1, 1)
    minutes = h["time_s"] / 60.0
    ax.plot(minutes, h["brake_temp_c"], label="heat stack")
    for col in ("housing_temp_c", "wheel_temp_c", "fuse_plug_temp_c", "indicated_temp_c"):
        if col in h:
            ax.plot(minutes, h[col], lw=1.0, label=col.removesuffix("_temp_c").replace("_", " "))
    on = "the reading" if s.get("takeoff_limit_on") == "indicated" else "the heat stack"
    ax.axhline(s["takeoff_limit_c"], color="k", ls="--", lw=0.8, label=f"takeoff limit on {on}")
    firsts = h.drop_duplicates("event")
    for t, event in zip(firsts["time_s"] / 60.0, firsts["event"]):
        if event.startswith(("landing", "turnaround", "RTO")) or event in ("taxi-in stop 1", "taxi-out stop 1"):
            ax.axvline(t, color="0.7", lw=0.6)
            ax.text(t, ax.get_ylim()[1], f" {event}", rotation=90, va="top", fontsize=7, color="0.4")
    ax.set(xlabel="time from the touchdown [min]", ylabel="temperature [C]")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.01, 0.5))
    case = case_text(getattr(result, "inputs", {}) or {})
    fig.suptitle(f"{result.title}\n{case}; {s.get('physics', '')} physics", fontsize=10)
    fig.tight_layout()
    return fig
