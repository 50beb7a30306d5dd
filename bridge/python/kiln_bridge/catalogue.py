"""The canonical field names (PROTOCOL.md section 5); foreign codes use exactly these."""
from .wire import FieldRead, FieldSpec

# name: (components, unit, direction)
CATALOGUE = {
    "gas_velocity": (3, "m/s", "fluid_to_particles"),
    "gas_pressure_gradient": (3, "Pa/m", "fluid_to_particles"),
    "gas_temperature": (1, "K", "fluid_to_particles"),
    "vapour_mass_fraction": (1, "kg/kg", "fluid_to_particles"),
    "gas_density": (1, "kg/m3", "fluid_to_particles"),
    "gas_viscosity": (1, "Pa s", "fluid_to_particles"),
    "gas_pressure": (1, "Pa", "fluid_to_particles"),
    "solid_volume_fraction": (1, "1", "particles_to_fluid"),
    "drag_coefficient": (1, "kg/(m3 s)", "particles_to_fluid"),
    "drag_momentum_explicit": (3, "N/m3", "particles_to_fluid"),
    "heat_source": (1, "W/m3", "particles_to_fluid"),
    "vapour_source": (1, "kg/(m3 s)", "particles_to_fluid"),
    "vapour_enthalpy_source": (1, "W/m3", "particles_to_fluid"),
}


def field(name):
    """The catalogue field `name` as a FieldSpec (ValueError listing the valid names)."""
    if name not in CATALOGUE:
        raise ValueError(f"'{name}' is not a catalogue field; valid: {', '.join(CATALOGUE)}")
    components, unit, _ = CATALOGUE[name]
    return FieldSpec(name, components, unit)


def fields(*names):
    return [field(n) for n in names]


def reads(*names, required=True):
    return [FieldRead(field(n), required) for n in names]
