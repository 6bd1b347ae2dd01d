#pragma once
// Running a deck: the solver's public entry point. The model is built from
// the resolved deck (include trees and *INCLUDE_TRANSFORM applied by the
// core), integrated with central differences, and everything a run report
// needs comes back in RunResult. Writing files is the caller's job
// (python/rigkit/solver.py and `rigkit run`).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "rigkit/core/deck.hpp"
#include "rigkit/core/diagnostics.hpp"

namespace rigkit::solver {

struct Progress {
  double time = 0, end_time = 0, dt = 0;
  int64_t cycle = 0;
  double energy_ratio = 1;     // total / (initial + external work)
  bool relaxing = false;       // in dynamic relaxation
  double relaxation_ratio = 0; // DR: current distortional KE / peak (converges below DRTOL)
};

enum class Settle : uint8_t {
  AsDeck,    // *CONTROL_DYNAMIC_RELAXATION as the deck defines it (none if absent)
  Damped,    // plain mass-proportional damping until kinetic energy settles, then the transient
  Kinetic,   // kinetic damping: undamped, every velocity set to zero at each peak of the kinetic energy
  None,      // ignore dynamic relaxation
};

// Inertia relief while settling: what holds a model that nothing holds
// along the road (a vehicle on free wheels) where it stands.
enum class Relief : uint8_t {
  None,
  Road,     // the model's whole net force normal to the body loads
  Driving,  // its net force along the deck's initial velocity (the way a vehicle rolls), Road without one
};

struct RunOptions {
  double end_time = -1;           // < 0: *CONTROL_TERMINATION ENDTIM
  int threads = 0;                // 0: OpenMP default
  bool skip_contact = false;      // run a deck with *CONTACT_* keywords without them
  Settle settle = Settle::AsDeck;
  double damped_settle_fraction = 0.05;  // Damped: critical-damping fraction
  double history_interval = -1;   // < 0: *DATABASE_GLSTAT / _NODOUT DT, else end_time / 1000
  std::vector<int64_t> history_nodes;  // node IDs (effective) to record, plus *DATABASE_HISTORY_NODE
  // Called every few hundred cycles and at the end; return false to stop.
  std::function<bool(const Progress&)> progress;
  // Gravity initialisation (rigkit gravity-init):
  bool settle_only = false;           // stop when the settle ends (no transient); the final state is the settled one
  double settle_ramp = 0;             // > 0: body loads with no relaxation curve are ramped in over this time while settling
  bool capture_state = false;         // fill RunResult::settled with what a restart deck needs
  bool initial_velocities = true;     // false: the deck's *INITIAL_VELOCITY_* are left out (at-rest checks)
  // settle_only: > 1 scales mass (as DT2MS < 0) to this many times the first
  // stable step while settling. The static state does not depend on mass;
  // gravity loads the physical mass.
  double settle_step_factor = 0;
  // After a mass-scaled settle: at most this many more cycles at the deck's
  // own masses and step, from rest, so that what carries load through a
  // penalty that follows mass and step (joints, SOFT 1 contacts) does so
  // with the restart deck's stiffness. 0: none.
  int64_t settle_finish_cycles = 20'000;
  // Settling with inertia relief (settle_only): the model's net force along
  // the road (Relief) is cancelled by one acceleration of everything free,
  // so a vehicle on free wheels cannot roll away while it settles.
  Relief settle_relief = Relief::None;
  int64_t settle_cycle_limit = 2'000'000;  // a settle that has not converged by then stops (not converged)
  // > 0: a settle converges only when, besides DRTOL, the out-of-balance
  // force is below this fraction of the body loads (gravity-init's static check).
  double settle_force_tolerance = 0;
};

// One record field a restart deck changes: the record whose first card is
// card `first_card` of keyword `keyword` of file `file` (indices into the
// deck the run read), its field `field` set to `value` (in its file's units).
struct FieldEdit {
  uint32_t file = 0, keyword = 0, first_card = 0;
  std::string field;
  double value = 0;
  std::string why;  // "discrete element 12: its settled deflection"
};

// The state of one element's integration points at the end of the run, as
// *INITIAL_STRESS_SHELL / _SOLID / _BEAM carry it: Cauchy stresses in
// global axes (6 per point, main-file units), effective plastic strains,
// for shells each point's zeta through the thickness, for integrated beams
// the section rule (RULE = QR).
struct ElementState {
  enum class Kind : uint8_t { Shell, Solid, Beam };
  int64_t element_id = 0, part_id = 0;
  Kind kind = Kind::Solid;
  int rule = 0;
  std::vector<double> stress, plastic_strain, zeta;
};

// A discrete spring at the end of the settle: the load it carries (tension
// positive) and its deflection, with its nodes so that springs in parallel
// (an air spring's Maxwell and quasi-static branches) can be summed.
struct SpringState {
  int64_t element_id = 0, part_id = 0, node1 = 0, node2 = 0;
  double force = 0, deflection = 0;
};

struct AirbagState {
  int64_t id = 0;
  double pressure = 0, volume = 0, initial_volume = 0;
};

// What a deck needs to start where this run ended (gravity-init): element
// states, the field edits that preload springs and airbags, and every piece
// of state neither can carry, one sentence each.
// The force a deformable part's elements put on a rigid body's nodes at the
// end of the settle (main-file units, global axes): what, for example, a
// leaf spring carries into its hangers.
struct BodyLoad {
  int64_t body_id = 0, part_id = 0;
  double force[3] = {0, 0, 0};
};

struct SettledState {
  std::vector<ElementState> elements;
  std::vector<BodyLoad> body_loads;
  std::vector<FieldEdit> edits;
  std::vector<AirbagState> airbags;
  std::vector<SpringState> springs;
  std::vector<std::string> not_kept;
};

// One dynamic-relaxation / damped-settle convergence check.
struct RelaxationSample {
  int64_t cycle = 0;
  double time = 0, kinetic = 0, ratio = 0;  // kinetic: the measure's window maximum; ratio to its peak
  double residual = 0;                      // out-of-balance force / body loads (L2) at the check
  int64_t leading_part = 0;                 // the part with the most kinetic energy at the check (0: none)
  double leading_share = 0;                 // its share of the model's kinetic energy then
};

// Energies at one output time (deck units). Per part: same order as
// RunResult::part_ids.
struct EnergySample {
  double time = 0;
  double kinetic = 0, internal = 0, hourglass = 0, damping = 0, rigid_wall = 0, external_work = 0;
  double added_mass = 0;  // mass added by DT2MS mass scaling, total
  double sliding = 0;     // contact interfaces: penalty springs plus friction and damping dissipation
  double momentum[3] = {0, 0, 0};  // sum of m v over the nodes and rigid bodies (v at the sample time)
  double total() const { return kinetic + internal + hourglass + damping + rigid_wall + sliding; }
  std::vector<double> part_kinetic, part_internal, part_hourglass;
};

struct NodeHistory {
  int64_t node_id = 0;
  std::vector<double> time, x, y, z, vx, vy, vz, ax, ay, az;
};

// An accelerometer (*ELEMENT_SEATBELT_ACCELEROMETER): its three nodes'
// histories give its frame; the caller turns them into local-frame
// accelerations.
struct AccelerometerHistory {
  int64_t id = 0;
  int64_t nodes[3] = {0, 0, 0};
};

struct RigidWallForce {
  int64_t id = 0;
  std::vector<double> time, normal_force, fx, fy, fz;
};

// One contact interface's force on its slave side (from the master side)
// and its energy, at the history interval.
struct ContactForceHistory {
  int64_t id = 0;
  std::vector<double> time, fx, fy, fz, energy;
  // The interface's impulse so far, summed every cycle (force x the interval
  // it acts over): what a sampled force history cannot give when the force
  // rings between samples.
  std::vector<double> impulse_x, impulse_y, impulse_z;
  // Where the force acts (force-weighted mean of the touching slave nodes;
  // NaN when nothing touches, and for ties and transducers).
  std::vector<double> cx, cy, cz;
};

// The force a penalty contact's master side exerts on one part of its slave
// side at the end of the run, and where it acts (force-weighted mean of the
// touching nodes): a tyre's load and its contact patch.
struct ContactPartLoad {
  int64_t part_id = 0;
  double force[3] = {0, 0, 0}, at[3] = {0, 0, 0};
};

// What one contact interface did over the run.
struct ContactSummary {
  int64_t id = 0;
  std::string title, keyword, form;  // form: "penalty", "tie (constraint)", "tie (penalty offset)"
  int64_t slave_nodes = 0, master_segments = 0;
  int64_t sorts = 0;                 // bucket sorts (the motion criterion decides when)
  int64_t active_cycles = 0;
  int64_t initial_penetrations = 0, nodes_moved = 0;  // at the start; moved (IGNORE 0) or tracked
  double largest_initial_penetration = 0;
  int64_t largest_initial_penetration_node = 0;
  int64_t tied = 0, untied = 0;
  double largest_tie_projection = 0;
  double peak_energy = 0, lowest_energy = 0;  // of the interface over the run
  double soft_stiffness_ratio = 0;   // SOFT 1: largest ratio of its stiffness to the SOFT 0 one
  int64_t stuck = 0;                 // _TIEBREAK: slave nodes stuck to their segments
  double seconds = 0;                // wall time spent in this interface (search, forces, constraints)
  double search_seconds = 0;         // of which in the broad phase (bucket sorts)
  int64_t edges = 0, beams = 0;      // _GENERAL: capsules checked edge to edge (beams and free shell edges), of which beams
  int64_t initial_edge_overlaps = 0; // _GENERAL: edge pairs overlapping at the start (tracked)
  std::vector<ContactPartLoad> part_loads;  // penalty contacts: by slave part, at the end of the run
};

struct PartSummary {
  int64_t id = 0;
  std::string title, formulation;  // formulation as run (substitutions named)
  bool viscous_hourglass = false;  // hourglass control of a viscous form (IHQ 1-3)
  double mass = 0, added_mass = 0;
  int64_t elements = 0, eroded = 0;
};

struct RunResult {
  enum class Status : uint8_t { Completed, Stopped, Failed };
  Status status = Status::Completed;
  std::string stop_reason;                 // Failed: element, part, time and what happened
  std::vector<std::string> approximations; // substitutions and simplifications, one sentence each
  std::vector<std::string> skipped;        // keywords not run (e.g. contacts with skip_contact)
  std::vector<Diagnostic> diagnostics;
  double end_time = 0, time_reached = 0;
  int64_t cycles = 0;
  double initial_dt = 0, smallest_dt = 0;
  int64_t controlling_element = 0;         // element that set the initial step
  bool relaxation_converged = false;
  double relaxation_time = 0;              // pseudo-time spent in dynamic relaxation
  int64_t relaxation_cycles = 0;
  std::vector<int64_t> part_ids;
  std::vector<PartSummary> parts;
  std::vector<EnergySample> energies;
  std::vector<NodeHistory> nodes;
  std::vector<AccelerometerHistory> accelerometers;
  std::vector<RigidWallForce> rigid_walls;
  std::vector<ContactForceHistory> contact_forces;
  std::vector<ContactSummary> contacts;
  std::vector<int64_t> final_node_id;      // final state, deck node order
  std::vector<double> final_xyz;           // deformed coordinates (3 per node, main-file frame)
  double wall_seconds = 0;
  // The mass the run moves, before mass scaling: deformable nodes' lumped
  // masses (elements, *ELEMENT_MASS, *ELEMENT_INERTIA) plus every rigid
  // body's (with *PART_INERTIA / CNRB _INERTIA as given).
  double model_mass = 0;
  double free_mass = 0;
  double settle_frequency = 0;  // the settle's last Rayleigh estimate of the lowest frequency (rad per time unit)  // of it, what no SPC or MAT_RIGID CON1 holds in all three translations
  // True when every cycle checked for shooting nodes (the check needs a
  // material wave speed, so decks of point masses and rigid bodies have none).
  bool shooting_nodes_checked = false;
  std::vector<RelaxationSample> relaxation;  // every convergence check of the settle
  bool settle_ramped = false;                // body loads were ramped in (RunOptions::settle_ramp)
  SettledState settled;                      // RunOptions::capture_state
  double settle_external_work = 0;           // work the loads did while settling
  double settle_relief_force[3] = {0, 0, 0}; // settle_relief: the net force along the road it cancelled at the end
  std::string settle_relief_withheld;         // settle_relief asked for but not applied: why (the supports that hold the model)
  double body_acceleration[3] = {0, 0, 0};   // the body loads' base acceleration at the end of the run (settle_only: the transient's at t = 0)
  double peak_node_speed = 0;                // fastest node of the transient (of the settle with settle_only)
  int64_t peak_node_id = 0, peak_node_part = 0;  // that node and its first part (0: none)
  double peak_node_time = 0;                 // when it was that fast
};

// The keywords a run cannot honour: unknown to the solver, or known but not
// supported in the form given. One entry per keyword block, with location.
std::vector<Diagnostic> unsupported_keywords(const Deck& deck, const RunOptions& options);

// Throws DeckError (listing every unsupported keyword at once) before the
// first cycle; a run that fails later returns Status::Failed with the reason.
RunResult run(const Deck& deck, const RunOptions& options = {});

}  // namespace rigkit::solver
