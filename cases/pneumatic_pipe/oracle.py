#!/usr/bin/python3
"""Independent oracle of the pneumatic line: steady two-stream heat exchange of gas and particles in
plug flow (no kiln code is used here).

All particles of a monodisperse feed follow the same path along the pipe axis (a riser: gravity
against the flow; no wall contact, no radial forces in a plug flow), so one particle's ODE gives the
whole solid stream:

    du/dt = beta (u_g - u) / m - g_axial           beta = (pi/8) mu d (Cd Re), Schiller-Naumann
    dx/dt = u                                       (Li-Mason 2002 eq. 4-5)
    u_g   = m_g / (rho_g eps A),  eps = 1 - m_s / (rho_p u A)   (steady continuity of both phases)

Steady, adiabatic energy balance of the two streams (heat-capacity flows C_s = m_s c_p,s and
C_g = m_g c_p,g, ratio R = C_s / C_g): T_g - T_g0 = -R (T_p - T_p0). The particle heats by
dT_p/dt = (T_g - T_p) / tau_p with tau_p = m c_p,s / (h pi d^2), h = Nu k / d (Li-Mason eq. 12-16,
exponent n = 3.5), so the temperature difference relaxes in closed form

    T_g - T_p = (T_g0 - T_p0) exp(-(1 + R) NTU(t)),   NTU(t) = integral_0^t dt' / tau_p(t')

towards the common temperature T_inf = (C_g T_g0 + C_s T_p0) / (C_g + C_s). NTU follows from the
residence time along the path (the kinematics above) and the Nusselt number at the local slip
Reynolds number; the air properties (viscosity, conductivity, heat capacity at the film temperature)
come from IAPWS's Lemmon et al. (2000) air formulation (Debian python3-iapws), not from kiln.
"""
import math
from dataclasses import dataclass

import numpy as np
from iapws.humidAir import Air

R_GAS, M_AIR = 8.314462618, 0.0289647


@dataclass
class Line:
    diameter_m: float        # particle
    density_kg_m3: float     # particle
    heat_capacity_J_kgK: float
    solids_kg_s: float
    gas_kg_s: float
    gas_heat_capacity_J_kgK: float
    gas_density_kg_m3: float  # the plug flow's (constant) gas density
    area_m2: float
    gas_T0_K: float
    particle_T0_K: float
    particle_u0_m_s: float
    gravity_axial_m_s2: float = 9.81  # against the flow (riser)
    pressure_Pa: float = 101325.0
    voidage_exponent: float = 3.5


_TABLE = {}


def air(T, p):
    """(viscosity Pa s, conductivity W/mK, c_p J/kgK) of dry air, Lemmon et al. 2000 via iapws,
    tabulated every 0.5 K at pressure p and interpolated linearly (the tables are smooth here)."""
    if p not in _TABLE:
        Ts = np.arange(250.0, 450.0 + 1e-9, 0.5)
        rows = []
        for t in Ts:
            a = Air(T=float(t), P=p * 1e-6)
            rows.append((a.mu, a.k, a.cp * 1e3))
        _TABLE[p] = (Ts, np.array(rows))
    Ts, v = _TABLE[p]
    if not Ts[0] <= T <= Ts[-1]:
        raise ValueError(f"air properties tabulated for 250-450 K only (T = {T} K)")
    return tuple(float(np.interp(T, Ts, v[:, k])) for k in range(3))


def li_mason_nu(re, pr, eps, n):
    """Li & Mason 2002 eq. 12-14."""
    f = eps ** n
    if re <= 200:
        return 2 + 0.6 * f * math.sqrt(re) * pr ** (1 / 3)
    if re <= 1500:
        return 2 + f * pr ** (1 / 3) * (0.5 * math.sqrt(re) + 0.02 * re ** 0.8)
    return 2 + 4.5e-5 * f * re ** 1.8


def schiller_naumann_cd_re(re):
    """Li & Mason 2002 eq. 5 times Re: max(24 (1 + 0.15 Re^0.687), 0.44 Re)."""
    return max(24 * (1 + 0.15 * re ** 0.687), 0.44 * re)


def solve(line: Line, length_m, dt=2e-4, x0=None):
    """Integrates one particle from the feed to length_m (RK4 in time). Returns a dict of arrays
    along the path: t_s, x_m, u_p, u_g, T_p, T_g, ntu, re, nu."""
    L = line
    m = L.density_kg_m3 * math.pi * L.diameter_m ** 3 / 6
    d = L.diameter_m
    R = L.solids_kg_s * L.heat_capacity_J_kgK / (L.gas_kg_s * L.gas_heat_capacity_J_kgK)
    dT0 = L.gas_T0_K - L.particle_T0_K

    def temperatures(ntu):
        dT = dT0 * math.exp(-(1 + R) * ntu)
        rise = (dT0 - dT) / (1 + R)
        return L.particle_T0_K + rise, L.gas_T0_K - R * rise

    def state(x, u, ntu):
        Tp, Tg = temperatures(ntu)
        eps = 1 - L.solids_kg_s / (L.density_kg_m3 * u * L.area_m2)
        ug = L.gas_kg_s / (L.gas_density_kg_m3 * eps * L.area_m2)
        mu_g, _, _ = air(Tg, L.pressure_Pa)
        slip = ug - u
        re_drag = L.gas_density_kg_m3 * abs(slip) * d / mu_g
        beta = math.pi / 8 * mu_g * d * schiller_naumann_cd_re(re_drag)
        Tf = 0.5 * (Tp + Tg)
        mu_f, k_f, cp_f = air(Tf, L.pressure_Pa)
        rho_f = L.pressure_Pa * M_AIR / (R_GAS * Tf)
        re = rho_f * abs(slip) * d / mu_f
        nu = li_mason_nu(re, cp_f * mu_f / k_f, eps, L.voidage_exponent)
        h = nu * k_f / d
        tau = m * L.heat_capacity_J_kgK / (h * math.pi * d * d)
        return (u, beta * slip / m - L.gravity_axial_m_s2, 1 / tau), (ug, Tp, Tg, re, nu)

    x, u, ntu, t = (x0 if x0 is not None else 0.5 * d), L.particle_u0_m_s, 0.0, 0.0
    rows = []
    while x < length_m:
        (k1, extra) = state(x, u, ntu)
        rows.append((t, x, u, extra[0], extra[1], extra[2], ntu, extra[3], extra[4]))
        k2, _ = state(x + 0.5 * dt * k1[0], u + 0.5 * dt * k1[1], ntu + 0.5 * dt * k1[2])
        k3, _ = state(x + 0.5 * dt * k2[0], u + 0.5 * dt * k2[1], ntu + 0.5 * dt * k2[2])
        k4, _ = state(x + dt * k3[0], u + dt * k3[1], ntu + dt * k3[2])
        x += dt / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
        u += dt / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
        ntu += dt / 6 * (k1[2] + 2 * k2[2] + 2 * k3[2] + k4[2])
        t += dt
        if u <= 0:
            raise ValueError(f"the particle falls back at x = {x:.3g} m: the gas cannot carry it")
    names = ("t_s", "x_m", "u_p", "u_g", "T_p", "T_g", "ntu", "re", "nu")
    out = {k: np.array(v) for k, v in zip(names, zip(*rows))}
    out["R"] = R
    out["T_inf"] = (L.gas_T0_K + R * L.particle_T0_K) / (1 + R)
    return out


def at(profile, x, key):
    return np.interp(x, profile["x_m"], profile[key])


def line_from_scene(scene):
    """The oracle's inputs from a plug-flow scene (a parsed TOML dict: [material], [[insertion]],
    [fluid.plug_flow], [dem] gravity)."""
    ins = scene["insertion"][0]
    pf = scene["fluid"]["plug_flow"]
    area = math.pi * pf["diameter_m"] ** 2 / 4 if "diameter_m" in pf else pf["width_m"] * pf["depth_m"]
    T0 = pf["inlet"]["temperature_K"]
    p = pf.get("pressure_Pa", 101325.0)
    rho_g = pf.get("density_kg_m3", p * M_AIR / (R_GAS * T0))
    axis = "xyz".index(pf["axis"][-1])
    sign = -1.0 if pf["axis"].startswith("-") else 1.0
    g_axial = -sign * scene["dem"]["gravity_m_per_s2"][axis]
    return Line(diameter_m=ins["diameter_m"], density_kg_m3=scene["material"]["dry_density_kg_per_m3"],
                heat_capacity_J_kgK=scene["material"]["solid_heat_capacity_J_per_kgK"],
                solids_kg_s=ins["mass_rate_kg_per_s"], gas_kg_s=rho_g * pf["inlet"]["superficial_velocity_m_s"] * area,
                gas_heat_capacity_J_kgK=pf.get("heat_capacity_J_kgK", 1006.0), gas_density_kg_m3=rho_g, area_m2=area,
                gas_T0_K=T0, particle_T0_K=ins["temperature_K"], particle_u0_m_s=ins["velocity_m_per_s"][axis] * sign,
                gravity_axial_m_s2=g_axial, pressure_Pa=p,
                voidage_exponent=scene.get("heat_transfer", {}).get("voidage_exponent", 3.5))


def write_csv(profile, path, every_m=0.05):
    """The oracle sampled every every_m along the pipe."""
    xs = np.arange(every_m, profile["x_m"][-1] + 1e-12, every_m)
    keys = ("t_s", "u_p", "u_g", "re", "nu", "T_p", "T_g")
    with open(path, "w") as f:
        f.write("x_m,residence_s,u_particle_m_s,u_gas_m_s,Re,Nu,T_particle_K,T_gas_K\n")
        for x in xs:
            f.write(f"{x:.4f}," + ",".join(f"{at(profile, x, k):.6g}" for k in keys) + "\n")


if __name__ == "__main__":
    import argparse
    import tomllib
    ap = argparse.ArgumentParser(description="the two-stream oracle of plug-flow pneumatic-line scenes")
    ap.add_argument("scenes", nargs="+")
    ap.add_argument("--csv", nargs="*", default=[], help="write the oracle of each scene to these files")
    a = ap.parse_args()
    for i, path in enumerate(a.scenes):
        with open(path, "rb") as f:
            sc = tomllib.load(f)
        line = line_from_scene(sc)
        prof = solve(line, sc["fluid"]["plug_flow"]["length_m"])
        print(f"{path}: R = {prof['R']:.4f}, T_inf = {prof['T_inf']:.3f} K, residence {prof['t_s'][-1]:.4f} s")
        for x in (0.1, 0.25, 0.5, 1.0, 1.5, 1.9):
            print(f"  x {x:5.2f} m: t {at(prof, x, 't_s'):.4f} s, u_p {at(prof, x, 'u_p'):.3f}, Re {at(prof, x, 're'):.0f}, "
                  f"Nu {at(prof, x, 'nu'):.2f}, T_p {at(prof, x, 'T_p'):.3f} K, T_g {at(prof, x, 'T_g'):.3f} K")
        if i < len(a.csv):
            write_csv(prof, a.csv[i])
