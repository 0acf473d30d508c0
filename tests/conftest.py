import pytest

from brake_model.params import load_aircraft


@pytest.fixture(scope="session")
def b737():
    return load_aircraft("B737-400")


@pytest.fixture(scope="session")
def b737_paper():
    """The heat stack as the paper computed Table 3 (rho c = 3.6e6 J/m^3K)."""
    return load_aircraft("B737-400:as-computed")
