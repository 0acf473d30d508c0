"""Names shared by the parameter files, the models and the command line. Plain constants and no
imports: the command line's parser is built from them before numpy is loaded."""

#: the landing autobrake settings a parameter file may give: Boeing's 1, 2, 3 and MAX, Airbus'
#: LO and MED ([autobrake] decel_<setting>_ft_s2 or _mps2)
AUTOBRAKE_SETTINGS = ("1", "2", "3", "max", "lo", "med")
#: a landing's brakings: maximum manual, or an autobrake setting (the parameter file says which it has)
LANDING_BRAKINGS = ("max-manual", *(f"autobrake-{k}" for k in AUTOBRAKE_SETTINGS))

#: the physics sets, the paper's first (--physics, the Python API's ``physics``, the sweep key;
#: brake_model.params.physics defines them)
PHYSICS_NAMES = ("paper", "best-estimate")
