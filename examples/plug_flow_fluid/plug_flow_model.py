"""The numerics of the plug-flow example fluid: a 1-D gas stream through a pipe or column, cells in
flow order, with gas energy and water-vapour balances. No bridge here (plug_flow.py attaches it),
so the model can be tested on its own (test_plug_flow.py).

Model (constant gas density rho and heat capacity c_p; gas volume fraction eps = 1 - solid fraction;
cell volume V = A dz; sources per unit cell volume, window averages from the particles):

    continuity  d(eps rho V)/dt     = F_in - F_out + S_v V                       (face mass flows F, kg/s)
    vapour      d(eps rho V Y)/dt   = F_in Y_up - F_out Y + S_v V
    energy      d(eps rho V c_p T')/dt = c_p (F_in T'_up - F_out T') + (q + q_v - L_ref S_v) V + U P dz (T_w - T)
    momentum    0 = -eps dp/ds + f_s - beta u                                  (no gas inertia, no wall friction)

with T' = T - 298.15 K. The particles send the vapour's enthalpy q_v relative to liquid water at
298.15 K, latent heat included (bridge/PROTOCOL.md section 5); the gas keeps that latent heat with its
vapour, not in its temperature, so the energy equation takes q_v - L_ref S_v (L_ref = h_fg at 298.15 K)
and the energy books count the mixture enthalpy c_p T' + L_ref Y (the same as kiln-fluid). Within a window
eps moves linearly from its previous value to the new one, so the face flows are constant over the
window: F_0 = rho U_in A at the inlet and F_{i+1} = F_i + S_v,i V - rho V (eps_new,i - eps_old,i)/dT.
Vapour and energy go by explicit first-order upwind sub-steps with dt <= courant x (gas mass of the
cell) / (its outflow + U P dz / c_p). The update is written in conservative form, so each window's
books close to rounding: stored(now) - stored(0) = in - out (+ wall) + source.
"""
import math
from dataclasses import dataclass, field

import numpy as np

T_REF = 298.15  # K: enthalpy reference (kiln::constants::enthalpy_reference_temperature)
L_REF = 2441.676e3  # J/kg: latent heat of water at T_REF (IAPWS-95, Wagner & Pruss 2002)
R_GAS = 8.314462618  # J/(mol K)
M_AIR, M_WATER = 0.0289647, 0.018015268  # kg/mol


class PlugFlowError(RuntimeError):
    """A state or a setting the plug flow cannot run with (the message says which and what to do)."""


def sutherland_viscosity(T):
    """Air viscosity, Pa s: Sutherland's law with White, Viscous Fluid Flow (3rd ed.), Table 1-2
    constants (mu_0 = 1.716e-5 Pa s at 273.15 K, S = 110.4 K); within 2 % from 170 to 1900 K."""
    return 1.716e-5 * (T / 273.15) ** 1.5 * (273.15 + 110.4) / (T + 110.4)


def ideal_gas_density(T, Y, p):
    """Humid air as an ideal-gas mixture of dry air and vapour mass fraction Y, kg/m3."""
    molar_mass = 1.0 / ((1.0 - Y) / M_AIR + Y / M_WATER)
    return p * molar_mass / (R_GAS * T)


@dataclass
class Settings:
    cells: int
    length_m: float
    area_m2: float
    perimeter_m: float
    inlet_velocity_m_s: float  # superficial (empty-duct) velocity at the inlet
    inlet_temperature_K: float
    inlet_vapour_mass_fraction: float
    density_kg_m3: float
    heat_capacity_J_kgK: float = 1006.0
    pressure_Pa: float = 101325.0  # at the outlet
    initial_temperature_K: float = None
    initial_vapour_mass_fraction: float = None
    wall_temperature_K: float = 293.15
    wall_heat_transfer_W_m2K: float = 0.0  # 0: adiabatic walls
    courant: float = 0.9


@dataclass
class Quantity:
    """Cumulative books of one quantity since t = 0 (stored: now; stored0: at t = 0)."""
    inflow: float = 0.0
    outflow: float = 0.0
    wall: float = 0.0
    source: float = 0.0
    stored: float = 0.0
    stored0: float = 0.0

    def imbalance(self):
        return self.stored - self.stored0 - (self.inflow - self.outflow + self.wall + self.source)


@dataclass
class Books:
    mass: Quantity = field(default_factory=Quantity)      # kg
    energy: Quantity = field(default_factory=Quantity)    # J, c_p (T - 298.15 K) + L_REF Y
    vapour: Quantity = field(default_factory=Quantity)    # kg
    received: dict = field(default_factory=lambda: {
        "solid_volume_time_received_m3s": 0.0, "heat_received_J": 0.0, "vapour_received_kg": 0.0,
        "vapour_enthalpy_received_J": 0.0})


class PlugFlow:
    """State and window advance of the plug flow; arrays are per cell in flow order (inlet first)."""

    def __init__(self, s: Settings):
        if s.cells < 1 or not (s.length_m > 0 and s.area_m2 > 0 and s.density_kg_m3 > 0 and s.inlet_velocity_m_s > 0):
            raise PlugFlowError("plug flow: cells >= 1, length, area, density and inlet velocity > 0 are required")
        self.s = s
        n = s.cells
        self.dz = s.length_m / n
        self.V = s.area_m2 * self.dz
        self.time = 0.0
        self.windows = 0
        self.eps = np.ones(n)
        self.T = np.full(n, s.initial_temperature_K if s.initial_temperature_K is not None else s.inlet_temperature_K)
        self.Y = np.full(n, s.initial_vapour_mass_fraction if s.initial_vapour_mass_fraction is not None
                         else s.inlet_vapour_mass_fraction)
        self.m_in = s.density_kg_m3 * s.inlet_velocity_m_s * s.area_m2  # kg/s
        self.F = np.full(n + 1, self.m_in)  # face mass flows of the last window, kg/s
        self.dpds = np.zeros(n)             # axial pressure gradient, Pa/m (along the flow)
        self.books = Books()
        self._restart_books()

    # ---- what the particles see -------------------------------------------------------------------
    def velocity(self):
        """Interstitial gas speed along the flow at the cell centres, m/s."""
        return 0.5 * (self.F[:-1] + self.F[1:]) / (self.s.density_kg_m3 * self.eps * self.s.area_m2)

    def pressure(self):
        """Absolute pressure at the cell centres, Pa: pressure_Pa at the outlet face, integrated upstream."""
        drop_after = np.concatenate([np.cumsum((self.dpds * self.dz)[::-1])[::-1][1:], [0.0]])
        return self.s.pressure_Pa - drop_after - 0.5 * self.dz * self.dpds

    def viscosity(self):
        return sutherland_viscosity(self.T)

    # ---- the window -------------------------------------------------------------------------------
    def set_initial_solid_fraction(self, phi):
        """Before the first window: the particles are there at t = 0, so the gas volume fraction starts
        at 1 - phi (instead of moving there from 1 over the first window). Restarts the books."""
        if self.windows:
            raise PlugFlowError("the initial solid fraction can only be set before the first window")
        self.eps = 1.0 - self._solid_fraction(phi)
        self._restart_books()

    def _solid_fraction(self, phi):
        phi = np.asarray(phi, dtype=float)
        if phi.shape != (self.s.cells,):
            raise PlugFlowError(f"solid_volume_fraction has shape {phi.shape}, expected ({self.s.cells},)")
        bad = ~((phi >= 0) & (phi < 1))
        if bad.any():
            i = int(np.argmax(bad))
            raise PlugFlowError(f"solid_volume_fraction {phi[i]} at cell {i} is outside [0, 1): the gas needs room")
        return phi

    def advance(self, dT, phi, beta=None, f_axial=None, q=None, S_v=None, q_v=None):
        """Advances by dT with the window-average sources (per cell, flow order; None = zero)."""
        s, n, V = self.s, self.s.cells, self.V
        zero = np.zeros(n)
        q = zero if q is None else np.asarray(q, dtype=float)
        S_v = zero if S_v is None else np.asarray(S_v, dtype=float)
        q_v = zero if q_v is None else np.asarray(q_v, dtype=float)
        if not (dT > 0 and math.isfinite(dT)):
            raise PlugFlowError(f"window length {dT} s (must be > 0)")
        phi = self._solid_fraction(phi)
        eps_new = 1.0 - phi
        eps_old = self.eps
        rho, cp = s.density_kg_m3, s.heat_capacity_J_kgK
        # face flows, constant over the window
        F = np.empty(n + 1)
        F[0] = self.m_in
        F[1:] = self.m_in + np.cumsum(S_v * V - rho * V * (eps_new - eps_old) / dT)
        if (F[1:] <= 0).any():
            i = int(np.argmax(F[1:] <= 0))
            raise PlugFlowError(f"the gas would flow backwards out of cell {i} (outflow {F[i + 1]:.3g} kg/s): the solid "
                                "fraction falls faster than the inlet flow can fill the room it leaves; a plug flow "
                                "cannot hold that (shorter windows or a larger inlet flow)")
        UPdz = s.wall_heat_transfer_W_m2K * s.perimeter_m * self.dz  # W/K per cell
        gas_mass = rho * V * np.minimum(eps_old, eps_new)
        dt_max = s.courant * float(np.min(gas_mass / (F[1:] + UPdz / cp)))
        steps = max(1, math.ceil(dT / dt_max * (1 - 1e-12)))
        dt = dT / steps
        Mv = rho * V * eps_old * self.Y
        E = rho * V * eps_old * cp * (self.T - T_REF)
        Y, Tp = self.Y.copy(), self.T - T_REF
        Y_in, Tp_in = s.inlet_vapour_mass_fraction, s.inlet_temperature_K - T_REF
        b = self.books
        wall_total = 0.0
        for k in range(steps):
            Y_up = np.concatenate([[Y_in], Y[:-1]])
            T_up = np.concatenate([[Tp_in], Tp[:-1]])
            wall = UPdz * (s.wall_temperature_K - T_REF - Tp)
            Mv += dt * (F[:-1] * Y_up - F[1:] * Y + S_v * V)
            E += dt * (cp * (F[:-1] * T_up - F[1:] * Tp) + (q + q_v - L_REF * S_v) * V + wall)
            b.vapour.outflow += dt * F[-1] * Y[-1]
            b.energy.outflow += dt * F[-1] * (cp * Tp[-1] + L_REF * Y[-1])
            wall_total += dt * wall.sum()
            M = rho * V * (eps_old + (eps_new - eps_old) * (k + 1) / steps)
            Y, Tp = Mv / M, E / (M * cp)
        self._check(Y, Tp + T_REF, dT)
        self.eps, self.Y, self.T, self.F = eps_new, Y, Tp + T_REF, F
        beta = zero if beta is None else np.asarray(beta, dtype=float)
        f_axial = zero if f_axial is None else np.asarray(f_axial, dtype=float)
        self.dpds = (f_axial - beta * self.velocity()) / self.eps
        # books: inflows and sources are exact products; stored is summed from the new state
        b.mass.inflow += self.m_in * dT
        b.mass.outflow += F[-1] * dT
        b.mass.source += float(S_v.sum()) * V * dT
        b.vapour.inflow += self.m_in * Y_in * dT
        b.vapour.source += float(S_v.sum()) * V * dT
        b.energy.inflow += self.m_in * (cp * Tp_in + L_REF * Y_in) * dT
        b.energy.source += float((q + q_v).sum()) * V * dT
        b.energy.wall += wall_total
        r = b.received
        r["solid_volume_time_received_m3s"] += float(phi.sum()) * V * dT
        r["heat_received_J"] += float(q.sum()) * V * dT
        r["vapour_received_kg"] += float(S_v.sum()) * V * dT
        r["vapour_enthalpy_received_J"] += float(q_v.sum()) * V * dT
        self._store()
        self.time += dT
        self.windows += 1
        return steps

    def _check(self, Y, T, dT):
        bad_T = ~(T > 0) | ~np.isfinite(T)
        if bad_T.any():
            i = int(np.argmax(bad_T))
            raise PlugFlowError(f"window to t = {self.time + dT:.6g} s: the gas temperature reached {T[i]:.4g} K in cell {i}: "
                                "the heat sink there removes more heat than the gas brings")
        bad_Y = ~((Y >= -1e-12) & (Y <= 1 + 1e-12))
        if bad_Y.any():
            i = int(np.argmax(bad_Y))
            raise PlugFlowError(f"window to t = {self.time + dT:.6g} s: the vapour mass fraction reached {Y[i]:.6g} in cell {i}: "
                                "the vapour_source there removes more vapour than the gas holds")

    def _store(self):
        M = self.s.density_kg_m3 * self.V * self.eps
        b = self.books
        b.mass.stored = float(M.sum())
        b.vapour.stored = float((M * self.Y).sum())
        b.energy.stored = float((M * (self.s.heat_capacity_J_kgK * (self.T - T_REF) + L_REF * self.Y)).sum())

    def _restart_books(self):
        self.books = Books()
        self._store()
        for q in (self.books.mass, self.books.energy, self.books.vapour):
            q.stored0 = q.stored

    def worst_relative_imbalance(self):
        worst = 0.0
        for q in (self.books.mass, self.books.energy, self.books.vapour):
            scale = max(abs(q.stored0), abs(q.stored), abs(q.inflow), abs(q.outflow), abs(q.wall), abs(q.source))
            if scale > 0:
                worst = max(worst, abs(q.imbalance()) / scale)
        return worst


BALANCE_COLUMNS = [
    "windows", "time_s", "window_s", "steps",
    "mass_in_kg", "mass_out_kg", "mass_source_kg", "mass_stored_kg", "mass_imbalance_kg",
    "energy_in_J", "energy_out_J", "energy_wall_J", "energy_source_J", "energy_stored_J", "energy_imbalance_J",
    "vapour_in_kg", "vapour_out_kg", "vapour_source_kg", "vapour_stored_kg", "vapour_imbalance_kg",
    "solid_volume_time_received_m3s", "heat_received_J", "vapour_received_kg", "vapour_enthalpy_received_J",
    "heat_in_solid_cells_J", "vapour_in_solid_cells_kg"]  # a plug flow has no solid cells: always 0
RECEIVED = BALANCE_COLUMNS[-6:-2]


def balance_row(model, window_s, steps):
    """One balance.csv row (BALANCE_COLUMNS): cumulative since t = 0, stored = now."""
    b = model.books
    row = [model.windows, model.time, window_s, steps]
    for q, wall in ((b.mass, False), (b.energy, True), (b.vapour, False)):
        row += [q.inflow, q.outflow] + ([q.wall] if wall else []) + [q.source, q.stored, q.imbalance()]
    # the last two columns are kiln-fluid's sources that fell into solid cells, so that the runner's
    # cross-process ledger (cases/runner/coupled_ledger.py) reads this balance.csv like kiln-fluid's
    return row + [b.received[c] for c in RECEIVED] + [0.0, 0.0]
