"""The two physics sets, chosen explicitly and recorded in every output.

* ``paper``: Daidzic's (2017) assumptions, as the paper computes: the residual thrust of Eq (9)
  (0.08 sigma T_max per engine, at every speed) and a takeoff thrust of sigma T_max that spools
  down with the file's time constant; steel's constant specific heat of Table 2; the tire data
  of Appendix A; the JSBSim hosts' own engines and their generic spool-down. The paper's
  validation rows come from this set and do not move.
* ``best-estimate``: the physics the published operational data need (docs/fidelity.md): the takeoff thrust lapse of a two-shaft turbofan with speed and altitude
  (Bartel and Young 2008), the engine's net idle thrust against the Mach number (a table per
  engine), the thrust's rundown after the throttle cut (a first-order lag of the file's time
  constant) in the point-mass model and commanded in the JSBSim host alike (the host's engine
  tables are made from the same laws); carbon steel's specific heat against temperature
  (Incropera Table A.1); aircraft tire friction (NASA TR R-20 dry, 14 CFR 25.109(c) wet) and the
  anti-skid and temperature sensor of the file's ``[physics.best-estimate]`` tables.

A parameter file gives the paper set in its sections, and the best-estimate set as the values a
``[physics.best-estimate.SECTION]`` table overrides or adds (merged over the sections, after a
variant). The set's laws are chosen here; its values come from the file.
"""
from __future__ import annotations

from dataclasses import dataclass

from brake_model.vocabulary import PHYSICS_NAMES


@dataclass(frozen=True)
class PhysicsSet:
    """One physics set: its laws (each switch names the alternative it takes) and the fields a
    parameter file must give for them ("section.key").

    steel_specific_heat : "constant" (the file's specific_heat_j_kgk, the paper's) or
        "temperature" (laws.heat_sink.steel_specific_heat)
    engines : "paper" (Eq 9 idle, sigma T_max at takeoff) or "engine-laws" (takeoff thrust lapse,
        the idle table, the rundown)
    host_engines : "host" (the JSBSim host's own engine tables and spool-down) or "laws" (the
        derived host's tables and its rundown made from the file's engine laws)
    host_rolling : "host" (the JSBSim host's own gear rolling-friction coefficient) or "file"
        (every gear contact of the derived host rolls with the file's aero.rolling_friction_coeff,
        the point-mass model's: the two models' rolling resistance the same)
    host_spoilers : which of a JSBSim host's own spoiler channels the pilot raises on the ground:
        "ground" (its ground spoilers alone, its speedbrake stowed) or "every-panel" (its flight
        spoilers on the speedbrake too, where it has its own ground spoilers: on the ground the speed
        brake lever raises every panel, 737 FCOM; hosts.jsbsim.spoilers.speedbrake_command)
    cooling_criterion : when a brake counts as cool: "mbe-reference" (the heat stack back at the
        MBE's reference temperature, the whole design MBE available again, Eq 24) or
        "no-special-procedure-heat" (the brake holds no more heat than an event at the
        no-special-procedure limit leaves in it: the cooling the published Boeing schedules'
        minutes follow; that limit is the event whose indicated peak reaches the file's dispatch
        limit)
    lift_off : a point-mass landing or schedule stop whose configuration's lift, spoilers stowed,
        carries the weight at its start: "rolls" (it is computed, the normal load held at zero until
        the spoilers unload the wing) or "refused" (LiftOffError: the airplane would fly, as the
        JSBSim host refuses it)
    adjusted_landings : the landings of the schedule's adjusted-energy table: "brakes-on-grid" (every
        mass at every brakes-on speed of the reference table, 80-180 KIAS) or "normal-touchdown"
        (each mass at the normal touchdown speeds below its VREF, where the file gives the VREF
        table; the grid otherwise)
    turnaround_stops : the braking events of ``brake-model turnaround`` (their heat, C11's):
        "constant-decel" (the command's constant decelerations, the landing's brakes taking 80 %
        of its kinetic energy, the RTO's all of it: the paper's analytic model) or "point-mass" (each
        share and mean deceleration those of the point-mass model's max-manual stop without reverse
        at the same mass, speed and airport: the airplane's drag, rolling, idle thrust and tire slip)
    turnaround_heat_path : the brake's temperatures through ``brake-model turnaround``: "lumped"
        (the paper's lumped stack, C11-C12, at the command's cooling coefficients; the takeoff
        limit judged on it) or "network" (the heat soak's network of stack, housing, wheel, fuse
        plug and sensor, the heat path the best-estimate cooling schedule is calibrated with; the
        takeoff limit judged on the sensor's reading, as the A320 FCTM's limits are readings, and
        the available energy and V_MBE at the network's stack: after a short turnaround it is far
        hotter than the lumped stack, which cools by the paper's constant coefficient)
    """

    name: str
    steel_specific_heat: str
    engines: str
    host_engines: str
    host_rolling: str
    host_spoilers: str
    cooling_criterion: str
    lift_off: str
    adjusted_landings: str
    turnaround_stops: str
    turnaround_heat_path: str
    requires: tuple[str, ...] = ()


PAPER = PhysicsSet("paper", steel_specific_heat="constant", engines="paper", host_engines="host",
                   host_rolling="host", host_spoilers="ground", cooling_criterion="mbe-reference", lift_off="rolls",
                   adjusted_landings="brakes-on-grid", turnaround_stops="constant-decel", turnaround_heat_path="lumped")
BEST_ESTIMATE = PhysicsSet(
    "best-estimate", steel_specific_heat="temperature", engines="engine-laws", host_engines="laws",
    host_rolling="file", host_spoilers="every-panel", cooling_criterion="no-special-procedure-heat", lift_off="refused",
    adjusted_landings="normal-touchdown", turnaround_stops="point-mass", turnaround_heat_path="network",
    requires=("engines.bypass_ratio", "engines.flat_rated_to_isa_plus_c", "engines.idle_thrust_table_mach",
              "engines.idle_thrust_table_fraction",
              "wheel_thermal.dispatch_limit_c"))
PHYSICS_SETS = {p.name: p for p in (PAPER, BEST_ESTIMATE)}


def physics_set(name: str) -> PhysicsSet:
    """The set of that name; a ParameterError naming ``physics`` and the names otherwise."""
    if name not in PHYSICS_SETS:
        from brake_model.errors import ParameterError
        raise ParameterError("physics", name, "-", " or ".join(PHYSICS_NAMES))
    return PHYSICS_SETS[name]
