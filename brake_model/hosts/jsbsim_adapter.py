"""Full-flight-dynamics rejected takeoff: JSBSim supplies the airplane (aerodynamics, ground
spoilers, engines and residual thrust, gear loads and so weight transfer); the brake model
(:mod:`brake_model.solvers.cosim`: wheel spin, tire slip, anti-skid, actuator, heat stack, fade)
computes each braked main contact's force and applies it every JSBSim step.

This is the only module of the package that imports jsbsim, and the only one that knows JSBSim's
units (lbf, ft, slug, Rankine, the XML's unit attributes) and sign conventions (body z down, so a
gear's body-z force is minus its normal load).

The airplane is derived at run time from the host model that the parameter file's ``[jsbsim]``
section names (shipped with the jsbsim package), written per run into a private temporary folder
(nothing of JSBSim's files is kept in this repository). :func:`derive_host` removes the network
inputs and outputs (parallel runs cannot collide), and applies what the section's ``override``
lists: the run's mass (fuel at the CG), the CG from the static main-gear share and the CG height,
the wheelbase, and the thrust per engine (the host's engine files scaled into the run's folder).
A LOCAL-frame external force carries the runway slope, and two systems of ours run in JSBSim's FCS
(:func:`_add_systems`): the pilot who holds the centreline, and the energy books.

Braking force: JSBSim's own brake command stays at 0; each step every braked contact's
``rolling_friction_coeff`` is set to mu_roll + F_brake / N, so that JSBSim applies F_brake at the
contact patch inside its friction model. All braked contacts are advanced by one compiled call
(:func:`brake_model.solvers.cosim_kernel.gears_step`), which speaks SI: this module converts.
"""
from __future__ import annotations

import math
import os
import shutil
import tempfile
import threading
import time
import xml.etree.ElementTree as ET
from collections import OrderedDict
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from brake_model._checks import check, check_choice
from brake_model._quiet import QuietStdout
from brake_model.errors import BrakeModelError, DataFileError, LiftOffError, ParameterError, SolverError
from brake_model.laws import atmosphere
from brake_model.laws.actuation import autobrake_integral_rate, autobrake_raw_command, autobrake_target, ramp_command
from brake_model.laws.brake_friction import brake_torque, clamping_force, coulomb_torque
from brake_model.laws.ground_roll import free_rolling_tire_force
from brake_model.paper.analytic import oxidation_margin
from brake_model.params import AircraftParameters, JsbsimHost
from brake_model.scenarios import RtoProcedure, rto_procedure
from brake_model._jit import jitable, kernel
from brake_model.solvers import brake_unit as bu
from brake_model.solvers import cosim_kernel as _kernel
from brake_model.solvers.cosim import GearBrakes
from brake_model.units import FT, G0_FPS2, KT, LB, LBF, PSI, SLUG, ZERO_C

IN = 0.0254
HZ = 120.0
HEADING_GAIN = 20.0      #: rudder/steering command per radian of heading error [-/rad]
YAW_RATE_GAIN = 10.0     #: rudder/steering command per rad/s of yaw rate [-/(rad/s)]
LATERAL_GAIN = 0.02      #: heading correction per metre off the centreline [rad/m]
STEER_REFERENCE_DEG = 35.0   #: the nose-wheel steering range the gains are for (the 737 host's) [deg]
#: per-wheel history columns ({} is the wheel, e.g. "left0")
WHEEL_COLUMNS = ("slip_{}", "wheel_speed_{}_radps", "pressure_{}_psi", "brake_mu_{}", "brake_temp_{}_c")
#: the force groups of JSBSim whose work the energy books keep
_GROUPS = ("aero", "prop", "gear", "external")
#: the pilot's channel runs every PILOT_RATE-th step (30 Hz: the airplane's yaw takes seconds)
PILOT_RATE = 4
#: the takeoff roll renews the free-rolling wheels' force every this many steps (0.2 s: the load
#: and the acceleration change over seconds)
FREE_ROLL_STEPS = 24
#: the true airspeed of the priming initialisation [ft/s] (see JsbsimRto._initial_conditions)
PRIME_SPEED_FPS = 100.0
#: JSBSim's length and mass units in its XML, to metres and kilograms
_LENGTH = {"IN": IN, "FT": FT, "M": 1.0}
_MASS = {"LBS": LB, "KG": 1.0, "SLUG": SLUG}


_QuietStdout = QuietStdout       # (the name the benchmarks import)


def _jsbsim():
    os.environ.setdefault("JSBSIM_DEBUG", "0")      # no banner from the C++ core
    import jsbsim  # noqa: PLC0415 - a core dependency, imported when a host run needs it
    return jsbsim


@dataclass(frozen=True)
class RtoConditions:
    """A rejected takeoff (SI; speeds are CAS [m/s] unless named ground speed).

    mass [kg]; v1 decision speed; brake_temp heat-stack temperature at brakes on [K]; alpha the
    combined cooling coefficient of the heat stacks [W/(m^2 K)]; vef engine-failure speed (None: a
    non-engine reject at V1); start_speed: start rolling steadily at this CAS instead of from brake
    release; braking "max-manual" or "autobrake" (RTO setting: maximum pressure at once);
    brake_ambient the cooling's ambient [K] (None: the OAT); fuel on board [kg] (None: the host's
    tank contents); main_gear_share places the CG (None: the parameter set's); procedure the pilot's
    actions after V1 (None: the standard one of the scenario data); history: record every step;
    hold: after the stop, hold the airplane on the parking brake for the procedure's hold time (off:
    no hold is simulated and the summary's hold_max_ground_speed_kt is None).
    landing: a landing instead: rolling at start_speed (the touchdown) with the throttles at idle,
    every action of the procedure from the start (give a landing procedure); braking may then also
    be "decel-target", the landing autobrake at ``decel`` [m/s^2] (the file's [autobrake] gains).
    """

    mass: float
    v1: float
    brake_temp: float
    alpha: float
    vef: float | None = None
    start_speed: float | None = None
    pressure_altitude: float = 0.0
    oat: float | None = None
    headwind: float = 0.0
    slope: float = 0.0
    surface: str = "dry"
    wear: float = 0.0
    anti_skid: bool = True
    braking: str = "max-manual"
    brake_ambient: float | None = None
    fuel: float | None = None
    main_gear_share: float | None = None
    reverse_thrust: bool = False
    procedure: RtoProcedure | None = None
    history: bool = True
    hold: bool = True
    landing: bool = False
    decel: float | None = None
    #: (target [m/s^2], switch speed, blend [m/s]): another target below a ground speed (the 737's MAX)
    decel_low_speed: tuple[float, float, float] | None = None


@dataclass
class RtoResult:
    summary: dict[str, Any]
    history: Any        #: a pandas DataFrame, or None for a summary-only run


# ============================================================================ the derived host
@dataclass(frozen=True)
class HostLayout:
    """What the run needs to know of the derived host: its file name, the gear-unit indices of the
    nose and of the braked main contacts, the braked wheels per main contact, and the engines."""

    name: str
    nose: int
    mains: tuple[int, ...]
    wheels_per_contact: int
    engines: tuple[int, ...]
    spec: JsbsimHost
    groups: tuple[str, ...] = _GROUPS      #: the force groups the energy books keep
    tank_capacity: tuple[float, ...] = ()  #: of each tank [kg]
    tank_contents: tuple[float, ...] = ()  #: the host's own fuel in each tank [kg]


def host_spec(ac: AircraftParameters) -> JsbsimHost:
    if ac.jsbsim is None:
        raise DataFileError(f"aircraft {ac.label}: no [jsbsim] section in {ac.path} (which JSBSim model hosts it)")
    return ac.jsbsim


def _length(e: ET.Element, default: str = "IN") -> float:
    """A location's unit in metres (JSBSim's default is inches)."""
    u = (e.get("unit") or default).upper()
    if u not in _LENGTH:
        raise BrakeModelError(f"JSBSim length unit {u!r} is not supported")
    return _LENGTH[u]


def _mass_unit(e: ET.Element | None, default: str = "LBS") -> float:
    u = ((e.get("unit") if e is not None else None) or default).upper()
    if u not in _MASS:
        raise BrakeModelError(f"JSBSim mass unit {u!r} is not supported")
    return _MASS[u]


def _set_location(loc: ET.Element, x: float | None = None, z: float | None = None) -> None:
    """Write x and/or z [m] into a location element, keeping its other coordinates (in inches)."""
    scale = _length(loc)
    vals = {k: float(loc.findtext(k)) * scale for k in ("x", "y", "z")}  # type: ignore[arg-type]
    if x is not None:
        vals["x"] = x
    if z is not None:
        vals["z"] = z
    loc.set("unit", "IN")
    for k, v in vals.items():
        loc.find(k).text = f"{v / IN:.4f}"  # type: ignore[union-attr]


def _contacts(root: ET.Element, spec: JsbsimHost) -> tuple[list[ET.Element], int, tuple[int, ...]]:
    contacts = root.find("ground_reactions").findall("contact")  # type: ignore[union-attr]
    names = [c.get("name") for c in contacts]

    def index(name: str) -> int:
        if name not in names:
            raise DataFileError(f"jsbsim host {spec.host} has no contact {name!r} (it has {', '.join(map(str, names))})")
        return names.index(name)
    return contacts, index(spec.nose_contact), tuple(index(n) for n in spec.main_contacts)


def derive_host(ac: AircraftParameters, workdir: str, root_dir: str, main_share: float | None = None,
                systems: bool = True, slope: bool = True) -> HostLayout:
    """Write the airplane derived from its JSBSim host into ``workdir`` (see the module docstring);
    the engine files it needs go to ``workdir/engine``. The run's mass and fuel are set at run time
    (:func:`_set_mass`: a point mass and the tanks' contents, all at the CG), so that one derived
    airplane serves every case of a sweep. ``main_share`` [-]; ``systems``: add our pilot and
    energy-book systems (off only to benchmark); ``slope``: the runway has one (the books then keep
    the work of the external force)."""
    spec = host_spec(ac)
    src = os.path.join(root_dir, "aircraft", spec.host, f"{spec.host}.xml")
    if not os.path.isfile(src):
        raise DataFileError(f"aircraft {ac.label}: jsbsim.host = {spec.host!r} is not shipped with the jsbsim "
                            f"package ({src})")
    tree = ET.parse(src)
    root = tree.getroot()
    for tag in ("input", "output"):
        for e in root.findall(tag):
            root.remove(e)
    contacts, nose, mains = _contacts(root, spec)
    _host_fixes(root, spec, contacts[nose])
    engines = root.find("propulsion").findall("engine")  # type: ignore[union-attr]
    if max(spec.engines) >= len(engines):
        raise DataFileError(f"aircraft {ac.label}: jsbsim.engines = {list(spec.engines)} but host {spec.host} has "
                            f"{len(engines)} engines")
    x_main = float(np.mean([float(contacts[i].findtext("location/x")) * _length(contacts[i].find("location"))
                            for i in mains]))
    x_cg, z_cg = _geometry(ac, spec, contacts, nose, mains, x_main, main_share)
    if x_cg is None:          # the host's own CG
        loc = root.find("mass_balance/location[@name='CG']")
        x_cg = float(loc.findtext("x")) * _length(loc)  # type: ignore[arg-type, union-attr]
    capacity, contents = _mass_at_cg(ac, root, x_cg, z_cg)
    _scale_engines(ac, spec, root, root_dir, os.path.join(workdir, "engine"))
    _add_slope_force(root, x_cg)
    groups = _GROUPS if slope else _GROUPS[:3]
    if systems:
        _add_systems(root, groups, _max_steer(contacts[nose], spec))
    name = f"bm_{spec.host.replace('-', '_')}"
    os.makedirs(os.path.join(workdir, name), exist_ok=True)
    host_dir = os.path.dirname(src)
    for f in os.listdir(host_dir):      # the host's own files its model names (an autopilot, a system)
        if f.endswith(".xml") and f != os.path.basename(src):
            shutil.copyfile(os.path.join(host_dir, f), os.path.join(workdir, name, f))
    tree.write(os.path.join(workdir, name, f"{name}.xml"))
    per = ac.airplane.braked_wheels // len(mains)
    return HostLayout(name, nose, mains, per, spec.engines, spec, groups, tuple(capacity), tuple(contents))


def _max_steer(nose: ET.Element, spec: JsbsimHost) -> float:
    """The nose contact's steering range [deg]."""
    el = nose.find("max_steer")
    value = float(el.text) if el is not None and el.text else 0.0
    unit = (el.get("unit") or "DEG").upper() if el is not None else "DEG"
    deg = math.degrees(value) if unit == "RAD" else value
    if not deg > 0.0:
        raise DataFileError(f"jsbsim host {spec.host}: its nose contact {spec.nose_contact!r} does not steer")
    return deg


def _host_fixes(root: ET.Element, spec: JsbsimHost, nose: ET.Element) -> None:
    """What the parameter file changes in the host besides mass, CG, wheelbase and thrust: the
    nose strut's spring, and systems left out."""
    if spec.nose_spring_lbs_ft is not None:
        el = nose.find("spring_coeff")
        if el is None:
            raise DataFileError(f"jsbsim host {spec.host}: its nose contact has no spring_coeff")
        el.text, el.attrib["unit"] = f"{spec.nose_spring_lbs_ft:.1f}", "LBS/FT"
    for name in spec.remove_systems:
        found = [e for e in root if e.tag in ("system", "autopilot", "flight_control") and e.get("file") == name]
        if not found:
            raise DataFileError(f"jsbsim host {spec.host} includes no system file {name!r} (jsbsim.remove_systems)")
        for e in found:
            root.remove(e)


def _geometry(ac: AircraftParameters, spec: JsbsimHost, contacts: list[ET.Element], nose: int,
              mains: tuple[int, ...], x_main: float, main_share: float | None) -> tuple[float | None, float | None]:
    """Move the nose contact to the wheelbase and place the CG (x from the static main-gear share,
    z at the CG height above the runway when the airplane stands at its MSTOW: the mains' static
    strut compression under that weight); returns the CG x and z [m] in the structural frame
    (None: the host's)."""
    a = ac.airplane
    if "wheelbase" in spec.override:
        if a.wheelbase is None:
            raise DataFileError(f"aircraft {ac.label}: jsbsim.override has wheelbase but airplane.wheelbase_m is missing")
        _set_location(contacts[nose].find("location"), x=x_main - a.wheelbase)  # type: ignore[arg-type]
    nose_loc = contacts[nose].find("location")
    wb = x_main - float(nose_loc.findtext("x")) * _length(nose_loc)  # type: ignore[arg-type, union-attr]
    if "cg" not in spec.override:
        if main_share is not None:
            raise ParameterError("main_gear_share", main_share, "-", "not given",
                                 f"aircraft {ac.label} keeps its host's CG (jsbsim.override has no cg)")
        return None, None
    if a.main_gear_static_share is None or a.cg_height is None:
        raise DataFileError(f"aircraft {ac.label}: jsbsim.override has cg but main_gear_static_share or "
                            f"cg_height_m is missing")
    share = a.main_gear_static_share if main_share is None else check("main_share", main_share, "-", lo=0.8, hi=0.97)
    x_cg = x_main - (1.0 - share) * wb
    # the wheel's contact point sinks by the strut's static compression under the main-gear load
    spring = [float(contacts[i].findtext("spring_coeff")) * LBF / FT for i in mains]   # lbs/ft -> N/m
    load = share * a.mstow * 9.80665 / len(mains)
    compression = float(np.mean([load / k for k in spring]))
    z_contact = float(np.mean([float(contacts[i].findtext("location/z")) * _length(contacts[i].find("location"))
                               for i in mains]))
    return x_cg, z_contact + compression + a.cg_height


#: the empty weight the derived file keeps [kg]; the rest of a run's mass is a point mass at the CG
EMPTY_MASS = 1000.0


def _mass_at_cg(ac: AircraftParameters, root: ET.Element, x_cg: float, z_cg: float | None) -> tuple[list, list]:
    """Put every mass of the airplane at the CG: the empty weight (EMPTY_MASS; the host's inertia
    stays), the tanks, and a point mass "payload" that :func:`_set_mass` fills per run. Returns the
    tanks' capacities and the host's contents [kg]."""
    mb = root.find("mass_balance")
    _set_location(mb.find("location[@name='CG']"), x=x_cg, z=z_cg)  # type: ignore[arg-type, union-attr]
    for pm in mb.findall("pointmass"):      # the host's payload and crew: the run's mass carries them
        mb.remove(pm)
    ew = mb.find("emptywt")  # type: ignore[union-attr]
    ew.text, ew.attrib["unit"] = f"{EMPTY_MASS / LB:.4f}", "LBS"  # type: ignore[union-attr]
    tanks = root.find("propulsion").findall("tank")  # type: ignore[union-attr]
    capacity, contents = [], []
    for t in tanks:
        cap_el, con_el = t.find("capacity"), t.find("contents")
        capacity.append(float(cap_el.text) * _mass_unit(cap_el))  # type: ignore[arg-type, union-attr]
        contents.append(float(con_el.text) * _mass_unit(con_el))  # type: ignore[arg-type, union-attr]
        cap_el.text, cap_el.attrib["unit"] = f"{capacity[-1] / LB:.4f}", "LBS"  # type: ignore[union-attr]
        con_el.text, con_el.attrib["unit"] = f"{contents[-1] / LB:.4f}", "LBS"  # type: ignore[union-attr]
        _set_location(t.find("location"), x=x_cg, z=z_cg)  # type: ignore[arg-type]
    cg = mb.find("location[@name='CG']")  # type: ignore[union-attr]
    pm = ET.SubElement(mb, "pointmass", name="payload")  # type: ignore[arg-type]
    ET.SubElement(pm, "weight", unit="LBS").text = "0.0"
    loc = ET.SubElement(pm, "location", unit="IN")
    for k in ("x", "y", "z"):
        ET.SubElement(loc, k).text = f"{float(cg.findtext(k)) * _length(cg) / IN:.4f}"  # type: ignore[arg-type]
    return capacity, contents


def _set_mass(fdm: Any, layout: HostLayout, mass: float, fuel: float | None) -> None:
    """The run's mass [kg] and fuel [kg] (None: the host's own), spread over the tanks by capacity."""
    capacity = layout.tank_capacity
    if fuel is None:
        contents = list(layout.tank_contents)
    else:
        check("fuel", fuel, "kg", lo=0.0, hi=sum(capacity))
        contents = [fuel * c / sum(capacity) for c in capacity]
    payload = mass - EMPTY_MASS - sum(contents)
    if payload < 0.0:
        raise ParameterError("mass", mass, "kg", f"> {EMPTY_MASS + sum(contents):.0f}",
                             "less than the fuel on board and the empty mass the derived airplane keeps")
    for i, kg in enumerate(contents):
        fdm[f"propulsion/tank[{i}]/contents-lbs"] = kg / LB
    fdm["inertia/pointmass-weight-lbs[0]"] = payload / LB


def _scale_engines(ac: AircraftParameters, spec: JsbsimHost, root: ET.Element, root_dir: str, engine_dir: str) -> None:
    """Copy every engine and thruster file the host uses into ``engine_dir``; with the thrust
    override, each engine's rated (and augmented) thrust scaled to the parameter set's thrust per
    engine (JSBSim's idle and spool tables are fractions of it, so they follow)."""
    os.makedirs(engine_dir, exist_ok=True)
    if "thrust" in spec.override:
        ac.require("engines")
    for e in root.find("propulsion").findall("engine"):  # type: ignore[union-attr]
        for kind, el in (("engine", e), ("thruster", e.find("thruster"))):
            fname = el.get("file") if el is not None else None
            if not fname:
                continue
            src, dst = os.path.join(root_dir, "engine", f"{fname}.xml"), os.path.join(engine_dir, f"{fname}.xml")
            if kind == "thruster" or "thrust" not in spec.override:
                shutil.copyfile(src, dst)
                continue
            tree = ET.parse(src)
            mil = tree.getroot().find("milthrust")
            if mil is None:
                raise DataFileError(f"jsbsim host {spec.host}: engine {fname} has no milthrust to scale")
            factor = ac.engines.max_thrust_per_engine / (float(mil.text) * LBF)  # type: ignore[union-attr, arg-type]
            for tag in ("milthrust", "maxthrust"):
                el2 = tree.getroot().find(tag)
                if el2 is not None:
                    el2.text = f"{float(el2.text) * factor:.3f}"  # type: ignore[arg-type]
            tree.write(dst)


def _add_slope_force(root: ET.Element, x_cg: float) -> None:
    """A LOCAL-frame external force along the runway (north) that carries the slope (added to the
    host's own external reactions, if it has some)."""
    ext = root.find("external_reactions")
    if ext is None:
        ext = ET.SubElement(root, "external_reactions")
    force = ET.SubElement(ext, "force", name="slope", frame="LOCAL")
    loc = ET.SubElement(force, "location", unit="IN")
    for k, v in (("x", x_cg / IN), ("y", 0.0), ("z", 0.0)):
        ET.SubElement(loc, k).text = f"{v:.3f}"
    d = ET.SubElement(force, "direction")
    for k, v in (("x", 1.0), ("y", 0.0), ("z", 0.0)):   # LOCAL x is north: the runway heading
        ET.SubElement(d, k).text = str(v)





def _fn(parent: ET.Element, expr: Any) -> None:
    """Append a JSBSim function expression: a float, a property path, or (op, *args)."""
    if isinstance(expr, (int, float)):
        ET.SubElement(parent, "value").text = repr(float(expr))
    elif isinstance(expr, str):
        ET.SubElement(parent, "property").text = expr
    else:
        e = ET.SubElement(parent, expr[0])
        for a in expr[1:]:
            _fn(e, a)


def _fcs_function(channel: ET.Element, name: str, expr: Any, output: str | None = None,
                  clip: tuple[float, float] | None = None) -> None:
    c = ET.SubElement(channel, "fcs_function", name=name)
    _fn(ET.SubElement(c, "function"), expr)
    if clip is not None:
        cl = ET.SubElement(c, "clipto")
        ET.SubElement(cl, "min").text = repr(clip[0])
        ET.SubElement(cl, "max").text = repr(clip[1])
    if output is not None:
        ET.SubElement(c, "output").text = output


def _add_systems(root: ET.Element, groups: tuple[str, ...] = _GROUPS, max_steer_deg: float = 35.0) -> None:
    """Our systems, evaluated by JSBSim's FCS at the start of every step (before the forces):

    * ``bm/pilot``: the pilot holds the centreline with nose-wheel steering and rudder, a PD on
      the wrapped heading error plus the lateral offset (the runway heads north; the offset is
      the longitude change times R cos(lat)); it also keeps the largest offset. In JSBSim a positive
      steering command yaws right and a positive rudder command yaws left. The channel runs from
      the engine failure or V1 (``bm/pilot-on``; before, the thrust is symmetric and the airplane
      rolls straight), every PILOT_RATE-th step.
    * ``bm/energy``: the work of each force group (aerodynamics, propulsion, gear, external) in
      every step, summed [ft lbf]. JSBSim advances the velocity with Adams-Bashforth 2, so the
      force that acted over a step is 1.5 F_j - 0.5 F_(j-1), and it moved the airplane at the mean
      of the velocities at the step's two ends; all three body components count (after an engine
      failure the airplane yaws, and side forces do work too). The FCS runs before the forces of a
      step, so it adds the work of the step before. The channel runs only while ``bm/books-on`` is
      set (from brakes-on); the external group only when there is a slope (its force is zero
      otherwise, and so is its work).
    """
    fcs = root.find("flight_control")
    at = list(root).index(fcs) if fcs is not None else len(root)
    sysm = ET.Element("system", name="brake-model")
    root.insert(at, sysm)       # systems run before the flight controls that read the commands
    for prop, value in (("bm/psi0-rad", 0.0), ("bm/lon0-rad", 0.0), ("bm/r-cos-lat-m", 6_378_137.0),
                        ("bm/books-on", 0.0), ("bm/max-lateral-m", 0.0), ("bm/pilot-on", 0.0),
                        *((f"bm/energy-{g}-ftlbf", 0.0) for g in groups)):
        ET.SubElement(sysm, "property", value=repr(value)).text = prop
    pilot = ET.SubElement(sysm, "channel", name="bm-pilot", execute="bm/pilot-on", execrate=str(PILOT_RATE))
    _fcs_function(pilot, "bm/lateral-m", ("product", ("difference", "position/long-gc-rad", "bm/lon0-rad"),
                                          "bm/r-cos-lat-m"))
    _fcs_function(pilot, "bm/max-lateral-calc", ("max", "bm/max-lateral-m", ("abs", "bm/lateral-m")),
                  "bm/max-lateral-m")
    d_psi = ("difference", "attitude/psi-rad", "bm/psi0-rad")
    _fcs_function(pilot, "bm/heading-error-rad", ("atan2", ("sin", d_psi), ("cos", d_psi)))
    _fcs_function(pilot, "bm/yaw-right-cmd",
                  ("sum", ("product", -HEADING_GAIN, ("sum", "bm/heading-error-rad",
                                                      ("product", LATERAL_GAIN, "bm/lateral-m"))),
                   ("product", -YAW_RATE_GAIN, "velocities/r-rad_sec")))
    # the same nose-wheel angle per error on every host: the gains are the 737's (35 deg of steering)
    _fcs_function(pilot, "bm/steer-cmd", ("product", STEER_REFERENCE_DEG / max_steer_deg, "bm/yaw-right-cmd"),
                  "fcs/steer-cmd-norm", (-1.0, 1.0))
    _fcs_function(pilot, "bm/rudder-cmd", ("product", -1.0, "bm/yaw-right-cmd"), "fcs/rudder-cmd-norm", (-1.0, 1.0))
    energy = ET.SubElement(sysm, "channel", name="bm-energy", execute="bm/books-on")
    for g in groups:       # one component adds the step's work to the sum (its own output)
        _fcs_function(energy, f"bm/energy-{g}-calc",
                      ("sum", f"bm/energy-{g}-ftlbf",
                       ("product", 0.5, "simulation/dt",
                        ("sum", *[("product",
                                   ("difference", ("product", 1.5, f"forces/fb{ax}-{g}-lbs"),
                                    ("product", 0.5, f"bm/fb{ax}-{g}-prev-lbs")),
                                   ("sum", f"velocities/{vel}-fps", f"bm/{vel}-prev-fps"))
                                  for ax, vel in zip("xyz", "uvw")]))), f"bm/energy-{g}-ftlbf")
        for ax in "xyz":
            _copy(energy, f"bm/fb{ax}-{g}-prev-lbs", f"forces/fb{ax}-{g}-lbs")
    for vel in "uvw":
        _copy(energy, f"bm/{vel}-prev-fps", f"velocities/{vel}-fps")


def _copy(channel: ET.Element, name: str, source: str) -> None:
    """A component that copies a property (a one-input summer: cheaper than a function)."""
    c = ET.SubElement(channel, "summer", name=name)
    ET.SubElement(c, "input").text = source


# ============================================================================ the run
class _Nodes:
    """JSBSim property nodes, looked up once (a string lookup per access would cost 0.5 us)."""

    def __init__(self, fdm: Any, layout: HostLayout) -> None:
        pm = fdm.get_property_manager()

        def node(path: str) -> Any:
            n = pm.get_node(path)
            if n is None:
                raise BrakeModelError(f"JSBSim property {path} does not exist in host {layout.spec.host}")
            return n
        self.node = node
        self.vg, self.vc = node("velocities/vg-fps"), node("velocities/vc-kts")
        self.uvw = [node(f"velocities/{a}-fps") for a in "uvw"]
        self.groups = layout.groups
        self.force = {g: [node(f"forces/fb{ax}-{g}-lbs") for ax in "xyz"] for g in layout.groups}
        self.force_prev = {g: [node(f"bm/fb{ax}-{g}-prev-lbs") for ax in "xyz"] for g in layout.groups}
        self.uvw_prev = [node(f"bm/{a}-prev-fps") for a in "uvw"]
        self.energy = {g: node(f"bm/energy-{g}-ftlbf") for g in layout.groups}
        self.lateral, self.max_lateral, self.books_on = node("bm/lateral-m"), node("bm/max-lateral-m"), node("bm/books-on")
        self.pilot_on = node("bm/pilot-on")
        self.h, self.mass = node("position/h-sl-ft"), node("inertia/mass-slugs")
        self.lift, self.drag = node("forces/fwz-aero-lbs"), node("forces/fwx-aero-lbs")
        self.thrust = [node(f"propulsion/engine[{i}]/thrust-lbs") for i in layout.engines]
        self.reverser = [node(f"propulsion/engine[{i}]/reverser-angle-rad") for i in layout.engines]
        self.throttle = [node(f"fcs/throttle-cmd-norm[{i}]") for i in layout.engines]
        self.roll = [node(f"gear/unit[{i}]/rolling_friction_coeff") for i in layout.mains]
        self.spoiler_cmd, self.spoiler_pos = node(layout.spec.spoiler_command), node(layout.spec.spoiler_position)
        self.slope = node("external_reactions/slope/magnitude")
        self.sigma = node("atmosphere/sigma")
        self.theta = node("attitude/theta-rad")
        self.hdot = node("velocities/h-dot-fps")
        self.x = node("position/distance-from-start-mag-mt")
        gr = fdm.get_ground_reactions()
        self.nose_unit = gr.get_gear_unit(layout.nose)
        self.main_units = [gr.get_gear_unit(i) for i in layout.mains]

    def speed2(self) -> float:
        """|V|^2 of the airplane [m^2/s^2]."""
        return sum(n.get_double_value() ** 2 for n in self.uvw) * FT * FT


@dataclass
class _Events:
    """What happened when, and the state at brakes-on that the books start from."""

    t_fail: float | None = None
    t_v1: float | None = None
    t_brakes: float | None = None
    x_brakes: float = 0.0
    cas_brakes: float = 0.0
    ke0: dict[str, float] = field(default_factory=dict)
    books0: list[tuple[float, float, float]] = field(default_factory=list)
    books_fcs0: dict[str, float] | None = None


class _Sequence:
    """The stopping actions after V1 (AC 25-7), each after its delay in the procedure; the
    engine failure at VEF. :meth:`update` runs every step until everything is done."""

    def __init__(self, fdm: Any, n: _Nodes, c: RtoConditions, proc: RtoProcedure, layout: HostLayout,
                 effectiveness: float, p_max: float) -> None:
        self.fdm, self.n, self.c, self.proc, self.layout = fdm, n, c, proc, layout
        self.eff, self.p_max = effectiveness, p_max
        self.vef = math.inf if c.vef is None else c.vef
        self.ev = _Events()
        self.failed = self.throttles_idle = self.spoilers_out = False
        self.p_cmd = 0.0
        self.autobrake: _Autobrake | None = None      #: the landing's deceleration target (set by the run)

    def fail_engine(self, t: float) -> None:
        """The critical engine really stops (a fuel cutoff: a running-flag reset relights it)."""
        self.fdm["propulsion/active_engine"] = self.layout.engines[0]
        self.fdm["propulsion/cutoff_cmd"] = 1
        self.fdm["propulsion/active_engine"] = -1
        self.n.throttle[0].set_double_value(0.0)
        self.n.pilot_on.set_double_value(1.0)     # the asymmetric thrust: the pilot now steers
        self.failed, self.ev.t_fail = True, t

    def update(self, t: float, vg: float, vc: float, E: np.ndarray) -> bool:
        """Take the actions due at t; True once every action is taken (nothing left to do)."""
        c, p, ev = self.c, self.proc, self.ev
        if vc >= self.vef and not self.failed:
            self.fail_engine(t)
        if ev.t_v1 is None:
            if vc < c.v1 and not c.landing:
                return False
            ev.t_v1 = t
            self.n.pilot_on.set_double_value(1.0)
        since = t - ev.t_v1
        if not self.throttles_idle and since >= p.delay_throttle:
            for th in self.n.throttle:
                th.set_double_value(0.0)
            self.throttles_idle = True
        if not self.spoilers_out and since >= p.delay_spoilers:
            self.n.spoiler_cmd.set_double_value(1.0)
            self.spoilers_out = True
        done = self.throttles_idle and self.spoilers_out and not c.reverse_thrust
        if c.reverse_thrust and since >= p.delay_reverse:
            self._reverse(vc)
        if since < p.delay_brakes:
            return False
        if ev.t_brakes is None:
            ev.t_brakes, ev.x_brakes, ev.cas_brakes = t, self.n.x.get_double_value(), vc
        if self.autobrake is not None:    # the landing's target: commanded every step to the stop
            self.p_cmd = self.autobrake.command(vg)
            return False
        if c.braking == "autobrake" or p.pedal_time <= 0:
            self.p_cmd = self.p_max       # the RTO setting: maximum pressure at once
        else:                             # the pilot's pedal: full pressure in pedal_time
            self.p_cmd = ramp_command(ev.t_brakes, 0.0, self.p_max / p.pedal_time, self.p_max, t)
        return done and self.p_cmd >= self.p_max

    def _reverse(self, vc: float) -> None:
        """The reversers turn the operating engines' thrust by arccos(-effectiveness); max reverse
        down to the cancel speed, then reverse idle."""
        for i, (rev, th) in enumerate(zip(self.n.reverser, self.n.throttle)):
            if i == 0 and self.failed:
                continue
            rev.set_double_value(math.acos(-self.eff))
            th.set_double_value(1.0 if vc > self.proc.reverse_cancel_speed else 0.0)


class _Autobrake:
    """The landing's deceleration-target autobrake in the host loop: the law of
    :mod:`brake_model.laws.actuation` (feed-forward plus integral with back-calculation), its
    integral advanced by explicit Euler at the host's step from the measured deceleration (the
    ground speed's change over the step), the friction at the hottest brake's temperature."""

    def __init__(self, target: float, low_speed: tuple[float, float, float] | None, gains: Any, unit: np.ndarray,
                 mass: float, brakes: int, v0: float, temp_of: Any) -> None:
        R = unit[bu.U_R]
        self.U, self.target, self.gains, self.temp_of = unit, target, gains, temp_of
        self.low = low_speed if low_speed is not None else (target, 0.0, 1.0)
        self.torque_ff_per_target = R * (mass + brakes * unit[bu.U_I] / (R * R)) / brakes
        self.integral, self.v_prev, self.dt = 0.0, v0, 1.0 / HZ

    def command(self, vg: float) -> float:
        """The pressure command [Pa] of this step, from the ground speed [m/s] now."""
        U = self.U
        accel = (vg - self.v_prev) / self.dt
        self.v_prev = vg
        mu = max(bu.unit_brake_mu(U, 0, self.temp_of()), 1e-3)
        per_pa = brake_torque(mu, U[bu.U_RB], clamping_force(1.0, U[bu.U_AP]), U[bu.U_ROTORS])
        a_t = autobrake_target(vg, self.target, *self.low)
        raw = autobrake_raw_command(self.torque_ff_per_target * a_t, U[bu.U_TAUF], per_pa, self.integral)
        p = min(max(raw, 0.0), U[bu.U_PMAX])
        self.integral += self.dt * autobrake_integral_rate(self.gains.integral_gain, a_t, accel, p - raw,
                                                           self.gains.tracking_time)
        return p


# ============================================================================ reuse
#: derived airplanes kept loaded per thread (a sweep worker runs case after case of one airplane)
_CACHE = threading.local()
_CACHE_SIZE = 4


def _key(ac: AircraftParameters, main_share: float | None, slope: bool) -> tuple:
    return (repr(ac), main_share, slope)


def _instance(ac: AircraftParameters, main_share: float | None, slope: bool) -> tuple[Any, HostLayout, bool]:
    """The loaded JSBSim instance of the airplane derived from its host, and whether it is fresh:
    derived and loaded once per thread and key (the files are read at load and deleted then),
    reused by the runs after (:func:`_rearm`)."""
    cache = getattr(_CACHE, "hosts", None)
    if cache is None:
        cache = _CACHE.hosts = OrderedDict()
    key = _key(ac, main_share, slope)
    if key in cache:
        cache.move_to_end(key)
        return (*cache[key], False)
    js = _jsbsim()
    root = js.get_default_root_dir()
    work = tempfile.mkdtemp(prefix="brake-model-jsbsim-")
    try:
        layout = derive_host(ac, work, root, main_share, slope=slope)
        with _QuietStdout():
            fdm = js.FGFDMExec(None)
            fdm.set_debug_level(0)
            ok = fdm.load_model_with_paths(layout.name, work, os.path.join(work, "engine"),
                                           os.path.join(root, "systems"))
        if not ok:
            raise BrakeModelError(f"JSBSim could not load the airplane derived from host {layout.spec.host}")
    finally:
        shutil.rmtree(work, ignore_errors=True)
    cache[key] = (fdm, layout)
    while len(cache) > _CACHE_SIZE:
        cache.popitem(last=False)
    return fdm, layout, True


def _drop(ac: AircraftParameters, main_share: float | None, slope: bool) -> None:
    getattr(_CACHE, "hosts", {}).pop(_key(ac, main_share, slope), None)


def clear_instances() -> None:
    """Forget every loaded JSBSim instance of this thread (the next run derives and loads anew)."""
    getattr(_CACHE, "hosts", {}).clear()


def _rearm(fdm: Any, layout: HostLayout) -> None:
    """Put a used instance back as a fresh load leaves it: our systems' sums, references and
    switches zero, every control neutral, the failed engine's fuel back on, the wind and the
    temperature bias gone; the run then sets its initial conditions as on a fresh load."""
    for g in layout.groups:
        fdm[f"bm/energy-{g}-ftlbf"] = 0.0
        for ax, vel in zip("xyz", "uvw"):
            fdm[f"bm/fb{ax}-{g}-prev-lbs"] = 0.0
            fdm[f"bm/{vel}-prev-fps"] = 0.0
    for prop in ("bm/books-on", "bm/pilot-on", "bm/max-lateral-m", "bm/lateral-m", "bm/psi0-rad", "bm/lon0-rad",
                 "fcs/steer-cmd-norm", "fcs/rudder-cmd-norm", "fcs/left-brake-cmd-norm", "fcs/right-brake-cmd-norm",
                 "atmosphere/delta-T", "atmosphere/wind-north-fps", "external_reactions/slope/magnitude",
                 layout.spec.spoiler_command):
        fdm[prop] = 0.0
    for i in layout.engines:
        fdm[f"fcs/throttle-cmd-norm[{i}]"] = 0.0
        fdm[f"propulsion/engine[{i}]/reverser-angle-rad"] = 0.0
    fdm["propulsion/active_engine"] = -1
    fdm["propulsion/cutoff_cmd"] = 0
    fdm.reset_to_initial_conditions(0)


class JsbsimRto:
    """One coupled RTO: build with a parameter set and conditions, then :meth:`run`."""

    def __init__(self, ac: AircraftParameters, cond: RtoConditions) -> None:
        self.ac, self.c = ac, self._validated(ac, cond)
        self.proc = cond.procedure or rto_procedure("rto")

    @staticmethod
    def _validated(ac: AircraftParameters, c: RtoConditions) -> RtoConditions:
        host_spec(ac)
        ac.require("heat_stack", "friction", "tire", "wheel", "actuator", "engines")
        check("mass", c.mass, "kg", lo=0.0, lo_open=True)
        if c.mass > 1.25 * ac.airplane.mstow:
            raise ParameterError("mass", c.mass, "kg", f"<= {1.25 * ac.airplane.mstow:g}",
                                 f"far above the maximum takeoff mass of {ac.label}")
        check("v1", c.v1, "m/s", lo=20.0, hi=130.0)
        if c.vef is not None:
            check("vef", c.vef, "m/s", lo=10.0, hi=130.0)
            if c.vef > c.v1:
                raise ParameterError("vef", c.vef / KT, "kt", f"<= V1 = {c.v1 / KT:g}", "engine failure after V1")
        if c.start_speed is not None:
            check("start_speed", c.start_speed, "m/s", lo=1.0, hi=c.v1)
        check("wear", c.wear, "-", lo=0.0, hi=1.0)
        check("brake_temp", c.brake_temp, "K", lo=0.0, lo_open=True, why="below absolute zero")
        check("alpha", c.alpha, "W/(m^2 K)", lo=0.0, hi=10_000.0)
        check("slope", c.slope, "rad", lo=-0.05, hi=0.05)
        check("headwind", c.headwind, "m/s", lo=-30.0, hi=50.0)
        if c.fuel is not None and c.fuel >= c.mass:
            raise ParameterError("fuel", c.fuel, "kg", f"< mass = {c.mass:g}")
        check_choice("braking", c.braking, ("max-manual", "autobrake", "decel-target"))
        if c.landing and (c.start_speed is None or c.vef is not None):
            raise ParameterError("start_speed", "(missing)", "m/s", "the touchdown CAS",
                                 "a landing starts rolling at its touchdown speed, without an engine failure")
        if c.braking == "decel-target":
            ac.require("autobrake")
            if not c.landing or c.decel is None:
                raise ParameterError("decel", "(missing)" if c.decel is None else c.decel, "m/s^2", "(0, 15]",
                                     "the deceleration-target autobrake is a landing's, with its target")
            check("decel", c.decel, "m/s^2", lo=0.0, lo_open=True, hi=15.0)
            if c.decel_low_speed is not None:
                low, v_sw, blend = c.decel_low_speed
                check("decel_low_speed target", low, "m/s^2", lo=0.0, lo_open=True, hi=15.0)
                check("decel_low_speed switch speed", v_sw, "m/s", lo=0.0)
                check("decel_low_speed blend", blend, "m/s", lo=0.0, lo_open=True)
        elif c.decel_low_speed is not None:
            raise ParameterError("decel_low_speed", str(c.decel_low_speed), "-", "none",
                                 "only the deceleration-target autobrake uses it")
        return c

    def run(self) -> RtoResult:
        ac, c = self.ac, self.c
        fdm, layout, fresh = _instance(ac, c.main_gear_share, c.slope != 0.0)
        try:
            with _QuietStdout():
                if not fresh:
                    _rearm(fdm, layout)
                return self._simulate(fdm, layout)
        except BaseException:
            _drop(ac, c.main_gear_share, c.slope != 0.0)   # a run cut short leaves no instance behind
            raise

    def _initial_conditions(self, fdm: Any, layout: HostLayout) -> None:
        """Standing (or rolling at the start speed) on the runway, trimmed on the ground; the wind
        after the trim (JSBSim's trim resets it)."""
        c = self.c
        _set_mass(fdm, layout, c.mass, c.fuel)
        fdm.set_dt(1.0 / HZ)
        fdm["ic/terrain-elevation-ft"] = c.pressure_altitude / FT
        if c.oat is not None:       # JSBSim's temperature bias is in Rankine
            fdm["atmosphere/delta-T"] = (c.oat - float(atmosphere.isa_temperature(c.pressure_altitude))) * 1.8
        fdm["ic/h-agl-ft"] = layout.spec.initial_height_ft
        fdm["ic/psi-true-deg"] = 0.0
        # JSBSim keeps b/2V and c/2V from the last time V was above 0.1 ft/s: an initialisation at
        # one speed first, so that a run from rest does not depend on what the instance ran before
        fdm["ic/vt-fps"] = PRIME_SPEED_FPS
        fdm.run_ic()
        fdm["ic/vc-kts"] = (0.0 if c.start_speed is None else c.start_speed) / KT
        if c.headwind and c.start_speed is not None:
            # the wind comes after the trim: the ground speed now is the true airspeed less the
            # headwind (from rest it stays zero; JSBSim's ground speed is a magnitude, so a negative
            # one would roll the airplane backwards)
            vg = fdm["ic/vt-kts"] - c.headwind / KT
            if vg <= 0.0:
                raise ParameterError("start_speed", c.start_speed / KT, "kt", f"> the headwind, {c.headwind / KT:g}",
                                     "the airplane would roll backwards")
            fdm["ic/vg-kts"] = vg
        landing_flap = layout.spec.landing_flap_command_norm
        fdm["fcs/flap-cmd-norm"] = (landing_flap if c.landing and landing_flap is not None
                                    else layout.spec.flap_command_norm)
        fdm.run_ic()
        fdm.get_propulsion().init_running(-1)
        try:
            fdm.do_trim(2)          # on the ground: the gear's loads balance the weight less the lift
        except Exception as exc:    # jsbsim.TrimFailureError (a RuntimeError): no balance on the gear
            raise LiftOffError(f"JSBSim cannot trim the airplane on its gear at {fdm['ic/vc-kts']:.0f} KCAS and "
                              f"{c.mass:,.0f} kg (at that speed the lift may carry it: start slower or heavier)"
                              ) from exc
        if c.headwind:
            fdm["atmosphere/wind-north-fps"] = -c.headwind / FT

    def _gears(self, layout: HostLayout, v_start: float, ambient: float) -> list[GearBrakes]:
        ac, c = self.ac, self.c
        hs = ac.heat_stack
        assert hs is not None
        U = bu.unit_parameters(ac, bu.UnitOptions(surface=c.surface, wear=c.wear, cooling="constant", alpha=c.alpha,
                                                  air_density=1.0, air_temp=ambient, anti_skid=c.anti_skid))
        return [GearBrakes(U, 1.0 / HZ, v_start, wheels=layout.wheels_per_contact, initial_temp=c.brake_temp)
                for _ in layout.mains]

    def _simulate(self, fdm: Any, layout: HostLayout) -> RtoResult:
        c, ac = self.c, self.ac
        self._initial_conditions(fdm, layout)
        n = _Nodes(fdm, layout)
        n.slope.set_double_value(-n.mass.get_double_value() * G0_FPS2 * math.sin(c.slope))  # downhill pushes
        # the pilot's references: the heading and the centreline at the start
        n.node("bm/psi0-rad").set_double_value(n.node("attitude/psi-rad").get_double_value())
        n.node("bm/lon0-rad").set_double_value(n.node("position/long-gc-rad").get_double_value())
        n.node("bm/r-cos-lat-m").set_double_value(6_378_137.0 * math.cos(fdm["position/lat-gc-rad"]))
        ambient = c.oat if c.oat is not None else float(atmosphere.isa_temperature(c.pressure_altitude))
        if c.brake_ambient is not None:
            ambient = check("brake_ambient", c.brake_ambient, "K", lo=0.0, lo_open=True)
        gears = self._gears(layout, n.vg.get_double_value() * FT, ambient)
        cg_height = n.node("position/h-agl-ft").get_double_value() * FT     # after the ground trim
        max_steps = int((2.0 * self.proc.time_limit + self.proc.delay_brakes + 1.0) * HZ)
        S = GearBrakes.bank(gears, ambient, record_rows=max_steps if c.history else 0)
        E = GearBrakes.inputs(S)
        seq = _Sequence(fdm, n, c, self.proc, layout, ac.engines.reverser_effectiveness,  # type: ignore[union-attr]
                        ac.friction.max_pressure)  # type: ignore[union-attr]
        for th in n.throttle:          # takeoff thrust from brake release (or from the start speed); idle landing
            th.set_double_value(0.0 if c.landing else 1.0)
        if c.braking == "decel-target":
            seq.autobrake = _Autobrake(c.decel, c.decel_low_speed, ac.autobrake, gears[0].P, c.mass,  # type: ignore
                                       ac.airplane.braked_wheels,
                                       n.vg.get_double_value() * FT, lambda: float(E[_kernel.E_TMAX]))
        loop = _Loop(fdm, n, seq, S, E, c.history, gears[0].P, layout.wheels_per_contact)
        _kernel.warm_up()
        wall0 = time.perf_counter()
        self._takeoff_roll(loop)
        self._brakes_on(loop, gears)
        v_final = self._stop(loop)
        wall = time.perf_counter() - wall0
        books = self._books(n, seq.ev, E)
        for r, mu in zip(n.roll, loop.mu_roll):
            r.set_double_value(mu)      # the co-simulated brakes let go
        hold_max = self._hold(fdm, n) if c.hold else None
        hist = self._history(gears, loop.rows, S) if c.history else None
        summary = self._summary(_Record(gears=gears, ev=seq.ev, books=books, t_end=loop.t, wall=wall,
                                        steps=loop.steps, E=E, n=n, v_final=v_final, hold_max=hold_max))
        summary["cg_height_at_rest_m"] = cg_height if c.start_speed is None else None
        return RtoResult(summary, hist)

    def _takeoff_roll(self, lp: "_Loop") -> None:
        """From brake release (or the start speed) to brakes-on: the pilot's actions at VEF and V1.
        The wheels roll free: JSBSim carries them, each main contact's friction its rolling
        coefficient plus the free-rolling tire force over its load (the wheels' inertia and
        bearings, :meth:`_Loop.free_roll`), renewed every FREE_ROLL_STEPS steps. With a history,
        the brake units are advanced at zero pressure to record them."""
        c, proc, seq, n = self.c, self.proc, lp.seq, lp.n
        get_vg, get_vc, run = n.vg.get_double_value, n.vc.get_double_value, lp.fdm.run
        dt = 1.0 / HZ
        first = 0.0 if c.landing else min(c.v1, seq.vef) / KT   # up to the first action (VEF or V1): JSBSim alone [kt]
        v_prev = get_vg() * FT
        lp.free_roll(0.0)
        if lp.rows is None:       # the tightest loop: FREE_ROLL_STEPS runs between two renewals
            while get_vc() < first:
                if lp.t > proc.time_limit:
                    raise SolverError(f"the airplane did not reach V1 = {c.v1 / KT:.1f} KCAS within "
                                      f"{proc.time_limit:g} s (CAS {get_vc():.1f} kt)", lp.t)
                k = 0
                while k < FREE_ROLL_STEPS and get_vc() < first:
                    run()
                    k += 1
                lp.steps += k
                lp.t = lp.steps * dt
                if k == FREE_ROLL_STEPS:
                    vg = get_vg() * FT
                    lp.free_roll((vg - v_prev) / (FREE_ROLL_STEPS * dt))
                    v_prev = vg
        while True:
            vg = get_vg() * FT
            if lp.steps % FREE_ROLL_STEPS == 0 and lp.steps:
                lp.free_roll((vg - v_prev) / (FREE_ROLL_STEPS * dt))
                v_prev = vg
            if lp.rows is not None or get_vc() >= first:
                seq.update(lp.t, vg, get_vc() * KT, lp.E)
                if seq.ev.t_brakes is not None:
                    return
            if seq.ev.t_v1 is None and lp.t > proc.time_limit:
                raise SolverError(f"the airplane did not reach V1 = {c.v1 / KT:.1f} KCAS within "
                                  f"{proc.time_limit:g} s (CAS {get_vc():.1f} kt)", lp.t)
            if lp.rows is not None:
                lp.load()
                lp.step(lp.S, vg, 0.0)
                lp.rows.append(lp.record())
            run()
            lp.steps += 1
            lp.t += dt

    def _brakes_on(self, lp: "_Loop", gears: list[GearBrakes]) -> None:
        """The brakes come on: without a history, the brake units catch up with the takeoff roll
        (they cooled at zero pressure, the wheels roll free); the books start from here (the state
        after the last step, before the next)."""
        n, E, seq = lp.n, lp.E, lp.seq
        vg = n.vg.get_double_value() * FT
        lp.load()
        if lp.rows is None and lp.steps:
            _kernel.idle_steps(lp.S, vg, lp.steps)
        seq.ev.ke0 = dict(m=n.mass.get_double_value() * SLUG, v=vg, v2=n.speed2(), h=n.h.get_double_value() * FT,
                          rot=sum(g.kinetic_energy() for g in gears), t=lp.t)
        seq.ev.books0 = [(ws.e_brake, ws.e_slip, ws.e_bearing) for g in gears for ws in g.wheels]
        E[_kernel.E_WORK] = 0.0
        n.books_on.set_double_value(1.0)

    def _stop(self, lp: "_Loop") -> float:
        """From brakes-on to the stop, coupled: each step the braked contacts' loads in, every brake
        unit advanced in one compiled call, each contact's force applied through its friction
        (mu_roll + F / N), JSBSim stepped. Returns the ground speed at the stop [m/s]."""
        proc, seq, n, E = self.proc, lp.seq, lp.n, lp.E
        get_vg, get_vc, run, advance = n.vg.get_double_value, n.vc.get_double_value, lp.fdm.run, lp.advance
        rows, record = lp.rows, lp.record
        dt, t, steps = 1.0 / HZ, lp.t, lp.steps
        t_limit, stop_speed = t + proc.time_limit, proc.stop_speed
        stopping, first = False, True
        try:
            while True:
                vg = get_vg() * FT
                if not stopping:
                    stopping = seq.update(t, vg, get_vc() * KT, E)
                if vg < stop_speed or t > t_limit:
                    if vg < stop_speed:
                        return vg
                    raise SolverError(f"the airplane did not stop within {proc.time_limit:g} s of brakes on", t)
                advance(vg, seq.p_cmd)
                if rows is not None:
                    rows.append(record())
                run()
                steps += 1
                t += dt
                if first:
                    # JSBSim's sums hold, after the first step with brakes on, the work of every step
                    # before it (see _add_systems): the stop's books start from here
                    seq.ev.books_fcs0 = {g: nd.get_double_value() for g, nd in n.energy.items()}
                    first = False
        finally:
            lp.t, lp.steps = t, steps

    @staticmethod
    def _row_reader(n: _Nodes) -> Any:
        """A function that reads the JSBSim side of one history row (JSBSim's units)."""
        getters = ([n.x.get_double_value, n.vc.get_double_value] + [th.get_double_value for th in n.thrust]
                   + [n.drag.get_double_value, n.lift.get_double_value, n.spoiler_pos.get_double_value])
        nose, theta, lat, hdot = n.nose_unit, n.theta.get_double_value, n.lateral.get_double_value, n.hdot.get_double_value
        return lambda: tuple(g() for g in getters) + (
            normal_load_lbf(nose.get_body_x_force(), nose.get_body_z_force(), theta()), lat(), hdot())

    def _books(self, n: _Nodes, ev: _Events, E: np.ndarray) -> dict[str, float]:
        """The energy books of the stop [J]: the increase of JSBSim's sums since brakes-on, plus the
        last step's work (JSBSim would add it at the start of the next step)."""
        if ev.books_fcs0 is None:
            raise SolverError("the airplane stopped before the brakes came on")
        dt = 1.0 / HZ
        uvw = [nd.get_double_value() for nd in n.uvw]
        prev = [nd.get_double_value() for nd in n.uvw_prev]
        e: dict[str, float] = {"external": 0.0}       # no slope: no external force, no work
        for g in n.groups:
            f_prev = [nd.get_double_value() for nd in n.force_prev[g]]
            w_last = 0.5 * dt * sum((1.5 * f.get_double_value() - 0.5 * fp) * (a + b)
                                    for f, fp, a, b in zip(n.force[g], f_prev, uvw, prev))
            e[g] = (n.energy[g].get_double_value() - ev.books_fcs0[g] + w_last) * LBF * FT
        e["brake_applied"] = float(E[_kernel.E_WORK])
        return e

    def _hold(self, fdm: Any, n: _Nodes) -> float:
        """Held by the brakes afterwards: below the stop speed the co-simulated tire force vanishes
        with the slip (regularised at standstill), so the parking brake (JSBSim's own brakes, static
        friction) holds the airplane against the idle thrust; the highest ground speed [kt] over
        the procedure's hold time."""
        fdm["fcs/left-brake-cmd-norm"] = 1.0
        fdm["fcs/right-brake-cmd-norm"] = 1.0
        vmax = 0.0
        for _ in range(int(self.proc.hold_time * HZ)):
            fdm.run()
            vmax = max(vmax, n.vg.get_double_value() * FT)
        return vmax / KT

    def _history(self, gears: list[GearBrakes], rows: list | None, S: np.ndarray) -> Any:
        """The history table (SI, unit-suffixed columns): JSBSim's rows converted, and the brake
        units' record from the kernel."""
        import pandas as pd
        ng, n_eng = len(gears), len(self.ac.jsbsim.engines)  # type: ignore[union-attr]
        jsb = np.array(rows, dtype=float).reshape(len(rows or []), 8 + n_eng)
        rec = GearBrakes.record(S)
        if len(rec) != len(jsb):
            raise BrakeModelError(f"the brake record has {len(rec)} rows for {len(jsb)} steps")
        sides = _gear_names(ng)
        dt = 1.0 / HZ
        vgs = rec[:, 0]
        cols: dict[str, np.ndarray] = {"time_s": np.arange(len(jsb)) * dt, "position_m": jsb[:, 0],
                                       "ground_speed_mps": vgs, "cas_kt": jsb[:, 1]}
        cols["decel_mps2"] = np.concatenate([[0.0], (vgs[:-1] - vgs[1:]) / dt])
        thr = jsb[:, 2:2 + n_eng] * LBF
        cols["thrust_n"] = thr.sum(axis=1)
        for i in range(n_eng):
            cols[f"thrust_{i}_n"] = thr[:, i]
        # JSBSim's wind-axis aerodynamic forces are [drag, side, lift], positive as named
        k = 2 + n_eng
        cols["drag_n"], cols["lift_n"], cols["spoiler_pos"] = jsb[:, k] * LBF, jsb[:, k + 1] * LBF, jsb[:, k + 2]
        cols["normal_load_nose_n"] = jsb[:, k + 3] * LBF
        for g, side in enumerate(sides):
            cols[f"normal_load_{side}_n"] = rec[:, 2 + 2 * g]
            cols[f"braking_force_{side}_n"] = rec[:, 3 + 2 * g]
        cols["pressure_cmd_psi"] = rec[:, 1] / PSI
        cols["lateral_offset_m"] = jsb[:, k + 4]
        cols["vertical_speed_mps"] = jsb[:, k + 5] * FT
        rows_per_gear = gears[0].W.shape[0]
        o = 2 + 2 * ng
        for g, (side, gb) in enumerate(zip(sides, gears)):
            for j in range(gb.n):     # grouped wheels: every wheel of a gear has its group's record
                base = o + (g * rows_per_gear + j % rows_per_gear) * len(_kernel.REC_WHEEL)
                slip, w, p, mu, temp = (rec[:, base + q] for q in range(len(_kernel.REC_WHEEL)))
                for name, values in zip(WHEEL_COLUMNS, (slip, w, p / PSI, mu, temp - ZERO_C)):
                    cols[name.format(f"{side}{j}")] = values
        return pd.DataFrame(cols)

    def _summary(self, r: "_Record") -> dict[str, Any]:
        c, ac, ev, e, n = self.c, self.ac, r.ev, r.books, r.n
        wheels = [ws for g in r.gears for ws in g.wheels]
        e_brake = [ws.e_brake - b[0] for ws, b in zip(wheels, ev.books0)]
        e_slip = sum(ws.e_slip - b[1] for ws, b in zip(wheels, ev.books0))
        e_bear = sum(ws.e_bearing - b[2] for ws, b in zip(wheels, ev.books0))
        m = n.mass.get_double_value() * SLUG
        d_ke = 0.5 * ev.ke0["m"] * ev.ke0["v2"] - 0.5 * m * n.speed2()
        d_rot = ev.ke0["rot"] - sum(g.kinetic_energy() for g in r.gears)
        d_pe = m * 9.80665 * (n.h.get_double_value() * FT - ev.ke0["h"])
        drag, thrust, slope_work = -e["aero"], e["prop"], e["external"]
        rolling = -e["gear"] - e["brake_applied"]
        dissipated = sum(e_brake) + e_slip + e_bear + drag + rolling - thrust - slope_work
        balance = abs((d_ke + d_rot - d_pe) - dissipated) / (0.5 * ev.ke0["m"] * ev.ke0["v2"])
        x_end = n.x.get_double_value()
        return {
            "aircraft": ac.label, "model": "jsbsim", "host": ac.jsbsim.host,  # type: ignore[union-attr]
            "accelerate_stop_distance_m": None if c.start_speed is not None else x_end,
            "braking_distance_m": x_end - ev.x_brakes,
            "stop_time_s": r.t_end - ev.t_brakes,  # type: ignore[operator]
            "max_ground_speed_kt": float(r.E[_kernel.E_VMAX]) / KT,
            "brakes_on_speed_kcas": ev.cas_brakes / KT,
            "brakes_on_ground_speed_kt": ev.ke0["v"] / KT,
            "brake_energy_per_brake_j": e_brake,
            "peak_brake_temp_c": float(r.E[_kernel.E_TMAX]) - ZERO_C,
            "oxidation_margin_c": oxidation_margin(ac, float(r.E[_kernel.E_TMAX])),
            "energy_brakes_j": sum(e_brake), "energy_tire_slip_j": e_slip, "energy_bearings_j": e_bear,
            "energy_drag_j": drag, "energy_rolling_j": rolling, "work_thrust_j": thrust,
            "work_slope_force_j": slope_work, "energy_potential_j": d_pe,
            "kinetic_energy_at_brakes_on_j": 0.5 * ev.ke0["m"] * ev.ke0["v"] ** 2,
            "energy_balance_rel_error": balance,
            "work_brake_force_j": e["brake_applied"], "wheel_kinetic_energy_released_j": d_rot,
            "engine_failure_time_s": ev.t_fail,
            "sigma": n.sigma.get_double_value(),
            "max_lateral_deviation_m": n.max_lateral.get_double_value(),
            "hold_max_ground_speed_kt": r.hold_max,
            "final_ground_speed_kt": r.v_final / KT,
            "wall_time_s": r.wall, "steps": r.steps,
        }


class _Loop:
    """The state of the coupled loop: time, steps, the nodes it touches (bound methods, looked up
    once), the bank of brake units and the history rows."""

    def __init__(self, fdm: Any, n: _Nodes, seq: _Sequence, S: np.ndarray, E: np.ndarray, history: bool,
                 unit: np.ndarray, wheels: int) -> None:
        self.fdm, self.n, self.seq, self.S, self.E = fdm, n, seq, S, E
        self.unit, self.wheels = unit, wheels
        self.unloaded = False
        self.t, self.steps = 0.0, 0
        self.mu_roll = [r.get_double_value() for r in n.roll]
        self.setters = [r.set_double_value for r in n.roll]
        self.step = _kernel.gears_step.compiled()      # (the fast entry point: see _stop)
        self.rows: list | None = [] if history else None
        self.record = JsbsimRto._row_reader(n) if history else None
        fx = [u.get_body_x_force for u in n.main_units]
        fz = [u.get_body_z_force for u in n.main_units]
        get_theta = n.theta.get_double_value
        i0, r0 = _kernel.E_GEARS, _kernel.E_GEARS + 2 * len(fx)
        pairs = list(zip(fx, fz, range(i0, i0 + len(fx))))
        sets = list(zip(self.setters, self.mu_roll, range(r0, r0 + len(fx))))

        def load() -> None:
            """The braked contacts' normal loads into the bank [N]."""
            theta = get_theta()
            for x, z, i in pairs:
                E[i] = normal_load_lbf(x(), z(), theta) * LBF

        def apply() -> None:
            """Each contact's braking force as its friction: mu_roll + F / N."""
            for setter, mu, i in sets:
                setter(mu + E[i])

        if len(fx) == 2:      # the common host (two braked contacts): one compiled call, the hot path
            x0, x1, z0, z1 = fx[0], fx[1], fz[0], fz[1]
            set0, set1 = self.setters
            mu0, mu1 = self.mu_roll
            fused = _two_gears_step.fast(S.copy(), 1.0, 0.0, 0.0, 0.0, -1.0, 0.0, -1.0)

            def advance(vg: float, p_cmd: float) -> None:
                """Loads in, the bank advanced, the forces applied (load, step and apply in one)."""
                f0, f1 = fused(S, vg, p_cmd, get_theta(), x0(), z0(), x1(), z1())
                set0(mu0 + f0)
                set1(mu1 + f1)
        else:
            step = self.step

            def advance(vg: float, p_cmd: float) -> None:
                load()
                step(S, vg, p_cmd)
                apply()
        self.load, self.apply, self.advance = load, apply, advance

    def free_roll(self, accel: float) -> None:
        """Each main contact's friction while its wheels roll free at the airplane's acceleration
        [m/s^2]: the rolling coefficient plus wheels x the free-rolling tire force over the load."""
        U, E = self.unit, self.E
        R = U[bu.U_R]
        w = self.n.vg.get_double_value() * FT / R
        tau = coulomb_torque(U[bu.U_TAUF], w, U[bu.U_WEPS])
        force = self.wheels * free_rolling_tire_force(accel, R, tau, U[bu.U_I])
        self.load()
        i0 = _kernel.E_GEARS
        weight = self.n.mass.get_double_value() * SLUG * 9.80665
        # airborne: the mains unloaded at two renewals in a row (a strut's bounce lasts less)
        off = all(E[i0 + i] < 0.01 * weight for i in range(len(self.setters)))
        if off and self.unloaded:
            raise LiftOffError(f"the airplane left the ground at {self.n.vc.get_double_value():.0f} KCAS, before the "
                              f"rejected takeoff's V1 (no rotation is commanded: the lift exceeded the weight)")
        self.unloaded = off
        for i, (setter, mu) in enumerate(zip(self.setters, self.mu_roll)):
            load = E[i0 + i]
            setter(mu + (force / load if load > 0.0 else 0.0))


@dataclass
class _Record:
    """What the summary is made of."""

    gears: list[GearBrakes]
    ev: _Events
    books: dict[str, float]
    t_end: float
    wall: float
    steps: int
    E: np.ndarray
    n: _Nodes
    v_final: float
    hold_max: float | None


@jitable(hot=True)
def normal_load_lbf(body_x_lbf: float, body_z_lbf: float, theta: float) -> float:
    """The normal load of a ground contact [lbf] from its body-axis forces and the pitch [rad]:
    JSBSim's body z points down through the floor, so with the nose up by theta a contact's
    friction (along -x) leans into body z; N = sin(theta) F_x - cos(theta) F_z."""
    return math.sin(theta) * body_x_lbf - math.cos(theta) * body_z_lbf


_bank_step = _kernel.gears_step.py_func


@kernel
def _two_gears_step(S: np.ndarray, v: float, p_cmd: float, theta: float, x0: float, z0: float, x1: float,
                    z1: float) -> tuple[float, float]:
    """The coupled step of a host with two braked contacts in one compiled call: their normal
    loads from JSBSim's body forces [lbf] and the pitch [rad] into the bank [N], the bank advanced
    at ground speed v [m/s] and pressure command p_cmd [Pa] (cosim_kernel.gears_step), the two
    force-over-load ratios [-] returned."""
    o = _kernel.S_HEAD + _kernel.E_GEARS
    S[o] = normal_load_lbf(x0, z0, theta) * LBF
    S[o + 1] = normal_load_lbf(x1, z1, theta) * LBF
    _bank_step(S, v, p_cmd)
    return S[o + 4], S[o + 5]


def _gear_names(n: int) -> list[str]:
    """History names of the braked contacts: left and right for two, gear0, gear1, ... otherwise."""
    return ["left", "right"] if n == 2 else [f"gear{i}" for i in range(n)]


def run_rto(ac: AircraftParameters, cond: RtoConditions) -> RtoResult:
    """Build and run one coupled JSBSim RTO."""
    return JsbsimRto(ac, cond).run()
