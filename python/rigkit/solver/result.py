"""What a run gives back: the native result (rigkit._rigkit.run) as a Python
object with numpy arrays, plus the options it ran with."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

# Energy channels in the names LS-DYNA's glstat uses (rigkit.vv reads them).
ENERGY_CHANNELS = {
    "kinetic_energy": "kinetic",
    "internal_energy": "internal",
    "hourglass_energy": "hourglass",
    "damping_energy": "damping",
    "rigid_wall_energy": "rigid_wall",
    "sliding_interface_energy": "sliding",
    "external_work": "external_work",
    "total_energy": "total",
    "added_mass": "added_mass",
}

NODE_COLUMNS = ("x", "y", "z", "vx", "vy", "vz", "ax", "ay", "az")


@dataclass
class Energies:
    """Energy samples; per-part arrays are (samples, parts) in ``part_ids`` order."""

    time: np.ndarray
    kinetic: np.ndarray
    internal: np.ndarray
    hourglass: np.ndarray
    damping: np.ndarray
    rigid_wall: np.ndarray
    sliding: np.ndarray           # contact interfaces: penalty springs, friction and damping
    external_work: np.ndarray
    added_mass: np.ndarray
    total: np.ndarray
    part_kinetic: np.ndarray
    part_internal: np.ndarray
    part_hourglass: np.ndarray
    momentum: np.ndarray = None   # (samples, 3): sum of m v, nodes and rigid bodies

    @classmethod
    def from_dict(cls, d: dict, parts: int) -> "Energies":
        n = len(d.get("time", ()))
        def arr(key: str, shape=None) -> np.ndarray:
            value = d.get(key)
            if value is None:
                return np.zeros(shape if shape is not None else n)
            return np.asarray(value, dtype=float)
        kinetic, internal, hourglass = arr("kinetic"), arr("internal"), arr("hourglass")
        damping, rigid_wall, sliding = arr("damping"), arr("rigid_wall"), arr("sliding")
        total = d.get("total")
        total = (kinetic + internal + hourglass + damping + rigid_wall + sliding) if total is None \
            else np.asarray(total, float)
        return cls(arr("time"), kinetic, internal, hourglass, damping, rigid_wall, sliding, arr("external_work"),
                   arr("added_mass"), total, arr("part_kinetic", (n, parts)), arr("part_internal", (n, parts)),
                   arr("part_hourglass", (n, parts)),
                   np.column_stack([arr("momentum_x"), arr("momentum_y"), arr("momentum_z")]) if n else np.zeros((0, 3)))

    def __len__(self) -> int:
        return int(self.time.size)


@dataclass
class RunResult:
    """A finished (or stopped, or failed) run. ``status`` is 'completed', 'stopped' or 'failed'."""

    status: str
    stop_reason: str
    approximations: list[str]
    skipped: list[str]
    diagnostics: list[dict]
    end_time: float
    time_reached: float
    cycles: int
    initial_dt: float
    smallest_dt: float
    controlling_element: int
    relaxation_converged: bool
    relaxation_time: float
    relaxation_cycles: int
    part_ids: np.ndarray
    parts: list[dict]
    energies: Energies
    nodes: dict[int, dict]            # node ID -> {"time", "x", ..., "az"} arrays
    accelerometers: list[dict]        # {"id", "nodes": (n1, n2, n3)}
    rigid_walls: list[dict]           # {"id", "time", "normal_force", "fx", "fy", "fz"}
    contacts: list[dict]              # per interface: what it did (see rigkit._rigkit.run's ContactSummary)
    contact_forces: list[dict]        # per interface: {"id", "time", "fx", "fy", "fz", "energy", "impulse_x", ...}
    final_node_id: np.ndarray
    final_xyz: np.ndarray             # (N, 3), main-file frame
    final_tc: np.ndarray
    final_rc: np.ndarray
    wall_seconds: float
    deck: str = ""
    options: dict = field(default_factory=dict)  # what the run was asked for (settle, threads, ...)
    verification: object = None       # rigkit.vv VerificationResult, or None when it could not be formed
    verification_error: str = ""      # why not
    outputs: list[str] = field(default_factory=list)  # files written, relative to out_dir
    out_dir: str = ""
    model_mass: float | None = None   # the mass the run moves (elements, point masses, inertias, rigid bodies), before mass scaling
    settle_frequency: float = 0.0     # the settle's last estimate of the lowest frequency (rad per deck time unit)
    free_mass: float | None = None    # of it, what no SPC or MAT_RIGID CON1 holds in x, y and z (what supports carry)
    shooting_nodes_checked: bool = False  # the solver checked every cycle for shooting nodes
    relaxation: dict = field(default_factory=dict)  # the settle's convergence checks: cycle, time, kinetic, ratio arrays
    settle_ramped: bool = False       # body loads were ramped in while settling
    settle_external_work: float = 0.0  # work the loads did while settling
    settle_relief_force: tuple = (0.0, 0.0, 0.0)  # inertia relief: the net force along the road it cancelled at the end
    settle_relief_withheld: str = ""  # inertia relief asked for and not applied: the supports that hold the model
    peak_node_speed: float = 0.0      # fastest node of the transient (of the settle when only the settle ran)
    peak_node_id: int = 0             # that node, its first part (0: none) and when it was that fast
    peak_node_part: int = 0
    peak_node_time: float = 0.0
    settled: dict = field(default_factory=dict)  # capture_state: element states, field edits, airbags, not_kept
    body_acceleration: tuple = (0.0, 0.0, 0.0)  # the body loads (gravity) at the end of the settle or run

    @classmethod
    def from_native(cls, d: dict, *, deck: str = "", options: dict | None = None) -> "RunResult":
        part_ids = np.asarray(d.get("part_ids", ()), dtype=np.int64)
        final = d.get("final", {})
        node_id = np.asarray(final.get("node_id", ()), dtype=np.int64)
        xyz = np.asarray(final.get("xyz", np.zeros((0, 3))), dtype=float).reshape(-1, 3)
        zeros = np.zeros(node_id.size, dtype=np.int64)
        nodes = {}
        for h in d.get("nodes", ()):
            nodes[int(h["node_id"])] = {k: np.asarray(h[k], dtype=float) for k in ("time",) + NODE_COLUMNS}
        return cls(
            status=str(d.get("status", "failed")), stop_reason=str(d.get("stop_reason", "")),
            approximations=list(d.get("approximations", ())), skipped=list(d.get("skipped", ())),
            diagnostics=list(d.get("diagnostics", ())), end_time=float(d.get("end_time", 0.0)),
            time_reached=float(d.get("time_reached", 0.0)), cycles=int(d.get("cycles", 0)),
            initial_dt=float(d.get("initial_dt", 0.0)), smallest_dt=float(d.get("smallest_dt", 0.0)),
            controlling_element=int(d.get("controlling_element", 0)),
            relaxation_converged=bool(d.get("relaxation_converged", False)),
            relaxation_time=float(d.get("relaxation_time", 0.0)), relaxation_cycles=int(d.get("relaxation_cycles", 0)),
            part_ids=part_ids, parts=[dict(p) for p in d.get("parts", ())],
            energies=Energies.from_dict(d.get("energies", {}), part_ids.size), nodes=nodes,
            accelerometers=[{"id": int(a["id"]), "nodes": tuple(int(n) for n in a["nodes"])}
                            for a in d.get("accelerometers", ())],
            rigid_walls=[{k: (int(w[k]) if k == "id" else np.asarray(w[k], dtype=float)) for k in
                          ("id", "time", "normal_force", "fx", "fy", "fz")} for w in d.get("rigid_walls", ())],
            contacts=[dict(c) for c in d.get("contacts", ())],
            contact_forces=[{k: (int(h[k]) if k == "id" else np.asarray(h.get(k, ()), dtype=float)) for k in
                             ("id", "time", "fx", "fy", "fz", "energy", "impulse_x", "impulse_y", "impulse_z", "cx", "cy", "cz")}
                            for h in d.get("contact_forces", ())],
            final_node_id=node_id, final_xyz=xyz,
            final_tc=np.asarray(final.get("tc", zeros), dtype=np.int64),
            final_rc=np.asarray(final.get("rc", zeros), dtype=np.int64),
            wall_seconds=float(d.get("wall_seconds", 0.0)), deck=deck, options=dict(options or {}),
            model_mass=float(d["model_mass"]) if "model_mass" in d else None,
            free_mass=float(d["free_mass"]) if "free_mass" in d else None,
            settle_frequency=float(d.get("settle_frequency", 0.0)),
            shooting_nodes_checked=bool(d.get("shooting_nodes_checked", False)),
            relaxation={k: np.asarray(v) for k, v in d.get("relaxation", {}).items()},
            settle_ramped=bool(d.get("settle_ramped", False)),
            settle_external_work=float(d.get("settle_external_work", 0.0)),
            settle_relief_force=tuple(float(f) for f in d.get("settle_relief_force", (0.0, 0.0, 0.0))),
            settle_relief_withheld=str(d.get("settle_relief_withheld", "")),
            peak_node_speed=float(d.get("peak_node_speed", 0.0)), settled=dict(d.get("settled", {})),
            peak_node_id=int(d.get("peak_node_id", 0)), peak_node_part=int(d.get("peak_node_part", 0)),
            peak_node_time=float(d.get("peak_node_time", 0.0)),
            body_acceleration=tuple(float(a) for a in d.get("body_acceleration", (0.0, 0.0, 0.0))))

    @property
    def completed(self) -> bool:
        return self.status == "completed"

    @property
    def contacts_skipped(self) -> list[str]:
        """The contact keywords this run did not honour (empty unless skip_contact)."""
        return [s for s in self.skipped if "CONTACT" in s.upper()]

    @property
    def total_mass(self) -> float:
        """The mass the solver moved (RunResult.model_mass: point masses and rigid
        bodies included) when known, else the sum of the parts'."""
        if self.model_mass is not None:
            return float(self.model_mass)
        return float(sum(p.get("mass", 0.0) for p in self.parts))

    @property
    def total_added_mass(self) -> float:
        from_parts = sum(p.get("added_mass", 0.0) for p in self.parts)
        history = float(self.energies.added_mass[-1]) if len(self.energies) else 0.0
        return float(max(from_parts, history))
