// run() and unsupported_keywords(): the solver's entry points. Builds the
// model, runs dynamic relaxation (or the damped settle) and the transient,
// and fills RunResult.
#include "rigkit/solver/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <fmt/format.h>
#include <omp.h>

#include "airbag/airbags.hpp"
#include "contact/contacts.hpp"
#include "curve/curve_table.hpp"
#include "model/block_factory.hpp"
#include "model/constraints.hpp"
#include "model/controls.hpp"
#include "model/deck_records.hpp"
#include "model/initial_stress.hpp"
#include "model/initial_velocity.hpp"
#include "model/keyword_support.hpp"
#include "model/loads.hpp"
#include "model/model.hpp"
#include "model/recorder.hpp"
#include "model/relief_direction.hpp"
#include "model/settled_state.hpp"
#include "model/rigid_wall.hpp"
#include "model/sets.hpp"
#include "model/simulation.hpp"
#include "model/time_step.hpp"
#include "discrete/discrete.hpp"
#include "joint/joints.hpp"
#include "rigkit/core/resolve.hpp"
#include "thermal/thermal_loads.hpp"

namespace rigkit::solver {

std::vector<Diagnostic> unsupported_keywords(const Deck& deck, const RunOptions& options) {
  ResolveOptions ro;
  ro.strict = false;
  const ResolvedModel model = resolve(deck, ro);
  return check_support(deck, model, options).refused;
}

namespace {

Diagnostic error_at(Location where, std::string message) {
  return Diagnostic{Severity::Error, "bad-input", std::move(where), std::move(message)};
}

// Node rows to record: the caller's, *DATABASE_HISTORY_NODE's and the
// accelerometers' nodes (their frame needs all three).
std::vector<uint32_t> history_rows(const Deck& deck, const Model& model, const SetIndex& sets, const RunOptions& opt,
                                   std::vector<AccelerometerHistory>& accelerometers) {
  std::vector<int64_t> ids = opt.history_nodes;
  std::vector<Diagnostic> problems;
  for (const Record& r : records_with_base(deck, "DATABASE_HISTORY_NODE")) {
    const Keyword& kw = r.keyword();
    if (has_option(kw, "SET") || has_option(kw, "SET_LOCAL")) {
      for (const char* f : {"id", "id1", "id2", "id3", "id4", "id5", "id6", "id7", "id8"}) {
        const int64_t sid = effective_id(deck, r, f, "set_node");
        if (sid == 0) continue;
        if (const auto* m = sets.node_set(sid)) ids.insert(ids.end(), m->begin(), m->end());
        else problems.push_back(error_at(r.where(f), fmt::format("node set {} is not defined", sid)));
      }
    } else {
      for (const char* f : {"id", "id1", "id2", "id3", "id4", "id5", "id6", "id7", "id8"})
        if (const int64_t id = effective_id(deck, r, f, "node"); id != 0) ids.push_back(id);
    }
  }
  for (const Record& r : records_with_base(deck, "ELEMENT_SEATBELT_ACCELEROMETER")) {
    AccelerometerHistory a;
    a.id = effective_id(deck, r, "eid", "accelerometer");
    a.nodes[0] = effective_id(deck, r, "n1", "node");
    a.nodes[1] = effective_id(deck, r, "n2", "node");
    a.nodes[2] = effective_id(deck, r, "n3", "node");
    for (int64_t id : a.nodes) ids.push_back(id);
    accelerometers.push_back(a);
  }
  std::vector<uint32_t> rows;
  for (int64_t id : ids) {
    auto row = model.resolved.nodes.find(id);
    if (!row) {
      problems.push_back(error_at({}, fmt::format("history node {} is not defined", id)));
      continue;
    }
    if (std::find(rows.begin(), rows.end(), *row) == rows.end()) rows.push_back(*row);
  }
  if (!problems.empty()) throw DeckError(std::move(problems));
  return rows;
}

// Springs and dampers are massless: each end needs mass from something else
// (an element, *ELEMENT_MASS, a rigid body), or its stable step is 0.
void check_spring_masses(Model& model, const RigidBodies* rigid, const std::vector<int32_t>& body_of,
                         const Constraints& constraints) {
  std::vector<Diagnostic> problems;
  // How many discrete element ends each rigid body carries (they share its mass).
  std::vector<int32_t> ends_on_body(rigid ? rigid->size() : 0, 0);
  if (rigid) {
    for (auto& b : model.blocks)
      if (dynamic_cast<DiscreteBlock*>(b.get()))
        for (size_t q = 0; q < b->size() * size_t(b->nodes_per_element()); ++q)
          if (const uint32_t r = b->connectivity()[q]; r < body_of.size() && body_of[r] >= 0) ++ends_on_body[size_t(body_of[r])];
  }
  for (auto& b : model.blocks) {
    auto* d = dynamic_cast<DiscreteBlock*>(b.get());
    if (!d) continue;
    if (rigid) d->use_rigid_body_masses(*rigid, model.nodes.x.data(), body_of, ends_on_body);
    d->use_fixed_nodes(constraints.fixed_dofs());
    for (const DiscreteBlock::MasslessEnd& e : d->massless_ends()) {
      const ResolvedPart* part = model.resolved.part(d->part_id());
      problems.push_back(error_at(
          part ? part->where : Location{},
          fmt::format("discrete element {} of part {}: node {} has no {}, so the element's stable time step is 0; "
                      "give the node {}",
                      e.element_id, d->part_id(), model.resolved.nodes.id[e.node_row],
                      e.rotary ? "rotary inertia (DRO = 1)" : "mass",
                      e.rotary ? "rotary inertia (*ELEMENT_INERTIA, a beam or shell, or a rigid body)"
                               : "mass (*ELEMENT_MASS, an element with mass, or a rigid body)")));
    }
  }
  if (!problems.empty()) throw DeckError(std::move(problems));
}

// What the constraint ties moved onto rigid bodies, given to the bodies:
// slaves on segments wholly on one body become its nodes, and the shares of
// the others' masses on a body's nodes join its mass, centre and inertia.
void tie_onto_rigid_bodies(const Contacts& contacts, Model& model, RigidBodies& rigid, std::vector<int32_t>& rigid_body,
                           Loads& loads, std::vector<std::string>& approximations) {
  const auto taken = contacts.for_rigid_bodies();
  const auto shares = contacts.masses_for_rigid_bodies();
  if (taken.empty() && shares.empty()) return;
  for (const auto& [row, body] : taken) {
    rigid.adopt_node(size_t(body), row, model.nodes);
    rigid_body[row] = body;
  }
  double shared = 0;
  for (const MassForBody& s : shares) {
    // The slave is loaded on its own mass and the tie carries that load over.
    rigid.add_point_mass(size_t(s.body), &model.nodes.x[3 * size_t(s.node)], s.mass, s.rotary, false);
    shared += s.mass;
  }
  rigid.initialise(model.nodes);
  loads.leave_out_rigid_nodes(rigid.is_slave());
  if (!taken.empty())
    approximations.push_back(fmt::format(
        "tied contact: {} slave node(s) tied to segments wholly on a rigid body became nodes of that body (a "
        "_CONSTRAINED_OFFSET gap then turns with the body)",
        taken.size()));
  if (!shares.empty())
    approximations.push_back(fmt::format(
        "tied contact: {:.6g} of tied slaves' mass, moved by the ties onto nodes of rigid bodies, joined those bodies' "
        "mass, centre and inertia as point masses at those nodes",
        shared));
}

// The mass the run moves, before mass scaling: the lumped masses of the
// nodes that are not rigid-body slaves (elements, *ELEMENT_MASS,
// *ELEMENT_INERTIA) plus every rigid body's mass (*PART_INERTIA and CNRB
// _INERTIA as given).
// With `spc` (the constraints), only the mass free to move: nodes whose three
// translations are fixed and bodies whose CON1 holds them are
// left out (what the supports of a settled model carry is the weight of the rest).
double moving_mass(const Model& model, const RigidBodies* rigid, const std::vector<uint32_t>& tied,
                   const Constraints* spc = nullptr) {
  auto held = [&](size_t i) { return spc && spc->translations_fixed(i); };
  double total = 0;
  for (size_t i = 0; i < model.nodes.size(); ++i)
    if ((!rigid || !rigid->is_slave()[i]) && !held(i)) total += model.nodes.mass[i] - model.nodes.added_mass[i];
  for (uint32_t r : tied)
    if (!held(r)) total -= model.nodes.mass[r];  // a tied node's mass is counted at its master segment's nodes
  if (rigid)
    for (size_t b = 0; b < rigid->size(); ++b)
      if (!spc || !rigid->translation_fixed(b)) total += rigid->body(b).mass;
  return total;
}

// Deformable elements give the model stiffness (springs count); without
// any, there are no vibrations for a damped settle to take out.
bool has_stiffness(const Model& model) {
  for (size_t b = 0; b < model.blocks.size(); ++b)
    if (!model.parts[size_t(model.block_part[b])].rigid && model.blocks[b]->size() > 0) return true;
  return false;
}

void record_peak_node(const Simulation& sim, RunResult& result) {
  result.peak_node_speed = sim.peak_node_speed();
  const Simulation::PeakNode p = sim.peak_node();
  result.peak_node_id = p.node;
  result.peak_node_part = p.part;
  result.peak_node_time = p.time;
}

}  // namespace

RunResult run(const Deck& deck, const RunOptions& opt) {
  const auto wall_start = std::chrono::steady_clock::now();
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  RunResult result;

  // Everything the deck asks for that the solver cannot do, at once.
  ResolvedModel resolved = resolve(deck);
  SupportReport support = check_support(deck, resolved, opt);
  if (!support.refused.empty()) throw DeckError(std::move(support.refused));
  result.skipped = std::move(support.skipped);
  result.approximations = std::move(support.approximations);
  result.diagnostics = resolved.diagnostics;

  const Controls controls = read_controls(deck);
  const CurveTable curves = CurveTable::build(deck);
  Model model = build_model(deck, std::move(resolved), controls, curves);
  for (auto& a : model.approximations) result.approximations.push_back(a);
  apply_initial_stresses(deck, model, result.approximations);
  const SetIndex sets(deck, model);
  Loads loads = Loads::build(deck, model, sets, curves);
  Constraints constraints = Constraints::build(deck, model, sets, curves);
  if (constraints.has_delayed_turns())
    result.approximations.push_back(
        "*BOUNDARY_PRESCRIBED_MOTION DOF 9-11, VAD 2, with a BIRTH time: the turn starts from where the nodes are at "
        "BIRTH and reads its curve at t - BIRTH");
  if (opt.initial_velocities) apply_initial_velocities(deck, model, sets, model.nodes);
  else if (!records_with_base(deck, "INITIAL_VELOCITY").empty() || !records_with_base(deck, "INITIAL_VELOCITY_GENERATION").empty())
    result.approximations.push_back("the deck's initial velocities were left out (the run starts at rest)");
  // A ramp given in cycles (settle_ramp < 0) gets its duration from the first
  // step; until then it holds the loads at 0.
  const double initial_ramp = opt.settle_ramp > 0 ? opt.settle_ramp : std::numeric_limits<double>::infinity();
  const std::string ramp_length =
      opt.settle_ramp > 0 ? fmt::format("{:.6g}", opt.settle_ramp) : fmt::format("{:g} cycles", -opt.settle_ramp);
  if (opt.settle_ramp != 0) loads.ramp_in_relaxation(initial_ramp);
  result.settle_ramped = loads.ramped_in_relaxation();
  if (result.settle_ramped)
    result.approximations.push_back(fmt::format(
        "settling: body loads with no relaxation curve (SIDR 0, no LCIDDR) were ramped in linearly over {} and "
        "held at their transient value at t = 0",
        ramp_length));
  const std::vector<double> initial_v = model.nodes.v, initial_omega = model.nodes.omega;

  Couplings couplings;
  RigidBodies rigid;
  bool any_rigid = std::any_of(model.parts.begin(), model.parts.end(), [](const ModelPart& p) { return p.rigid; });
  for (const char* k : {"CONSTRAINED_NODAL_RIGID_BODY", "CONSTRAINED_SPOTWELD"})
    if (!records_with_base(deck, k).empty()) any_rigid = true;
  if (any_rigid) {
    rigid = RigidBodies::build(deck, model.resolved, model.nodes, model.node_parts);
    rigid.initialise(model.nodes);
    couplings.rigid = &rigid;
    // Body loads (gravity) act on each rigid body's own mass at its CG.
    loads.leave_out_rigid_nodes(rigid.is_slave());
    std::vector<uint8_t> loaded(rigid.size(), 0);
    for (size_t b = 0; b < rigid.size(); ++b)
      for (uint32_t r : rigid.body(b).nodes) loaded[b] |= loads.body_load_on(r) ? 1 : 0;
    rigid.load_bodies(std::move(loaded));
  }
  if (constraints.has_rigid_motion()) constraints.bind_rigid_bodies(rigid, model);
  // Each node row's rigid body (-1 none): the springs' masses and the contacts need it.
  std::vector<int32_t> rigid_body(model.nodes.size(), -1);
  if (couplings.rigid)
    for (size_t b = 0; b < rigid.size(); ++b)
      for (uint32_t r : rigid.body(b).nodes) rigid_body[r] = int32_t(b);
  check_spring_masses(model, couplings.rigid, rigid_body, constraints);
  // Contacts and ties (ties move their slaves' masses to the master nodes).
  std::vector<double> tied_in = model.nodes.mass;  // less the masses before the ties move theirs
  std::unique_ptr<Contacts> contacts =
      Contacts::build(deck, model, sets, rigid_body, constraints.prescribed_nodes(), opt.skip_contact, result.approximations);
  for (size_t i = 0; i < tied_in.size(); ++i) tied_in[i] = model.nodes.mass[i] - tied_in[i];
  loads.leave_out_tied_mass(std::move(tied_in));
  if (contacts) tie_onto_rigid_bodies(*contacts, model, rigid, rigid_body, loads, result.approximations);
  const std::vector<uint32_t> tied_nodes = contacts ? contacts->driven_nodes() : std::vector<uint32_t>{};
  result.model_mass = moving_mass(model, couplings.rigid, tied_nodes);
  result.free_mass = moving_mass(model, couplings.rigid, tied_nodes, &constraints);
  Joints joints = Joints::build(deck, model.resolved);
  if (joints.size() > 0) {
    // A slave node moves with its body: the joint spring sees the body's mass
    // (CNRB nodes are often massless themselves).
    if (couplings.rigid) joints.use_rigid_body_masses(rigid, model.nodes);
    couplings.participants.push_back(&joints);
    result.approximations.push_back(
        "joints are penalty springs (stiffness from RPS, the nodes' masses and the step); their energy is counted as internal");
  }
  std::vector<uint8_t> wall_skip = constraints.prescribed_nodes();
  if (couplings.rigid)
    for (size_t i = 0; i < wall_skip.size(); ++i) wall_skip[i] |= rigid.is_slave()[i];
  RigidWalls walls = RigidWalls::build(deck, model, sets, wall_skip, result.approximations);
  // Tyres (*AIRBAG_SIMPLE_PRESSURE_VOLUME) and thermal pre-tension (*LOAD_THERMAL_VARIABLE).
  Airbags airbags = Airbags::build(deck, model, sets, curves);
  if (!airbags.empty()) {
    couplings.participants.push_back(&airbags);
    result.approximations.push_back(
        "airbags (*AIRBAG_SIMPLE_PRESSURE_VOLUME): uniform gauge pressure from the enclosed volume, p A / 4 per segment "
        "node; the pressure's work is counted as external work, the gas is not in the energy total");
    // gravity-init brings the tyres' pressure in with the gravity it ramps:
    // both start at 0, in the deck's unloaded shape, so the settle starts in
    // balance. Gravity on the deck's own relaxation curve leaves the bags as
    // the deck gives them (LCIDDR, or their pressure).
    if (result.settle_ramped) {
      airbags.ramp_in_relaxation(initial_ramp);
      if (airbags.ramped_in_relaxation())
        result.approximations.push_back(fmt::format(
            "settling: airbags without LCIDDR had their pressure ramped in linearly over {} with the body loads",
            ramp_length));
    }
  }
  ThermalLoads thermal = ThermalLoads::build(deck, model, sets, curves);
  if (!thermal.empty()) {
    thermal.attach(model);
    couplings.participants.push_back(&thermal);
    // A settle whose end state a restart deck starts from must hold the
    // pre-tension the transient would build in its first milliseconds.
    thermal.follow_transient_while_settling(opt.settle_only);
    result.approximations.push_back(
        std::string("*LOAD_THERMAL_VARIABLE: one temperature per element (the mean of its nodes'), no heat conduction; ") +
        (opt.settle_only ? "while settling, a record without LCIDR follows its transient curve through the settle's "
                           "pseudo-time (so a shrink pre-tension is built before the state is saved)"
                         : "in dynamic relaxation without LCIDR the temperature stays at its transient value at time 0"));
  }

  if (contacts) couplings.participants.push_back(contacts.get());  // last: ties move the forces of the others too

  result.end_time = opt.end_time >= 0 ? opt.end_time : controls.end_time;
  if (!opt.settle_only && !(result.end_time > 0) && controls.end_cycle <= 0)
    throw DeckError({error_at({}, "no end time: give *CONTROL_TERMINATION ENDTIM or RunOptions::end_time")});
  const double interval = opt.history_interval > 0 ? opt.history_interval
                          : controls.glstat_dt > 0 ? controls.glstat_dt
                          : controls.nodout_dt > 0 ? controls.nodout_dt
                                                   : result.end_time / 1000;
  std::vector<uint32_t> rows = history_rows(deck, model, sets, opt, result.accelerometers);

  // Shooting nodes: a node faster than 10 x the largest wave speed of any
  // material. Elastic waves carry particle speeds far below the wave speed,
  // and impacts in the models this solver targets (vehicles, barriers) are
  // two orders below it, so only an instability gets there.
  double wave = 0;
  for (const ModelPart& p : model.parts) wave = std::max(wave, p.wave_speed);
  const double shooting_speed = 10 * wave;

  TimeStep time_step(model, controls);
  std::optional<MassState> deck_mass;  // a mass-scaled settle's finish returns to it
  double first_step = 0;               // the deck's first stable step (before the settle's factor)
  if (opt.settle_step_factor > 1) {
    if (!opt.settle_only)
      throw DeckError({error_at({}, "settle_step_factor needs settle_only: the transient would run with the settle's mass")});
    const double first = time_step.compute(model, 1.0).dt;  // the stable step before the factor
    if (first > 0) {
      if (opt.settle_finish_cycles > 0) {
        deck_mass = save_mass(model, time_step);
        first_step = first;
      }
      time_step.scale_mass_to(model, opt.settle_step_factor * first);
      result.approximations.push_back(fmt::format(
          "settling with mass scaling to {:g} x the first stable step ({:.6g}): the settled state is static, so it does "
          "not depend on mass (gravity loads the physical mass); contact stiffness from nodal mass and step (SOFT 1) "
          "and the damped settle's frequency see the scaled mass",
          opt.settle_step_factor, opt.settle_step_factor * first));
    }
  }
  if (time_step.mass_scaling()) {
    if (controls.dt2ms > 0)
      result.approximations.push_back(
          "DT2MS > 0 is run like DT2MS < 0: mass is added to elements below the target step, none is removed from the others");
    result.approximations.push_back(
        "mass scaling: an element's mass is estimated from its block's nodal masses shared by element count at each node");
  }
  result.approximations.push_back(
      "dynamic relaxation convergence uses the kinetic energy of the deformable nodes and the rigid bodies, the largest "
      "over a window of at least NRCYCK cycles and one period of the frequency estimated by a Rayleigh quotient of the "
      "displacement (at most a quarter of the settle so far), as the distortional kinetic energy (a model moving as a whole does not converge); "
      "with a force tolerance, the largest out-of-balance force sampled every NRCYCK cycles over the same window; the "
      "relaxation factor and the damped settle act on the rigid bodies too");
  Simulation sim(model, loads, constraints, walls, time_step, couplings, shooting_speed);
  // What a restart deck needs from where the run is now (the thermal loads
  // held at their temperatures of `phase`).
  auto capture_state = [&](Phase phase) {
    result.settled = capture_settled_state(model, airbags, couplings.rigid, contacts != nullptr);
    for (FieldEdit& e : thermal.restart_edits(phase, sim.time())) result.settled.edits.push_back(std::move(e));
  };

  double base_total = 0;  // total energy at the start of the transient
  bool first = true;      // the transient's first cycle is still to come
  // Total energy over what the model had plus what was done on it (1 when
  // energy is conserved); 1 before the transient's first cycle.
  auto energy_ratio = [&](bool relaxing) {
    const Energies& e = sim.energies();
    if (relaxing || first || base_total + e.external_work == 0) return 1.0;
    return e.total() / (base_total + e.external_work);
  };
  auto progress = [&](bool relaxing, double ratio, double end) -> bool {
    if (!opt.progress) return true;
    Progress p;
    p.energy_ratio = energy_ratio(relaxing);
    p.time = sim.time();
    p.end_time = end;
    p.dt = sim.dt();
    p.cycle = sim.cycles();
    p.relaxing = relaxing;
    p.relaxation_ratio = ratio;
    return opt.progress(p);
  };
  auto fail = [&](const std::string& why) {
    result.status = RunResult::Status::Failed;
    result.stop_reason = why;
  };

  // Settling: dynamic relaxation as the deck defines it, or damping.
  // IDRFLG -999: no relaxation even where curves ask for it (restart decks).
  const bool deck_relaxation = opt.settle == Settle::AsDeck && controls.idrflg != -999 &&
                               (loads.any_in_relaxation() || controls.idrflg == 1);
  // Without stiffness there is nothing to settle: the Rayleigh estimate of
  // the lowest frequency stays 0, so does the damping, and the settle would
  // run to the cycle limit.
  const bool settling_asked = opt.settle == Settle::Damped || opt.settle == Settle::Kinetic;
  const bool damped = settling_asked && has_stiffness(model);
  const bool kinetic = damped && opt.settle == Settle::Kinetic;
  if (settling_asked && !damped)
    result.approximations.push_back(
        "damped settle not run: the model has no deformable elements (point masses and rigid bodies only), so there "
        "is no vibration to damp; the transient starts from the deck's state");
  bool ok = true;
  if (deck_relaxation || damped) {
    CycleOptions co;
    co.phase = damped && !loads.any_in_relaxation() ? Phase::Transient : Phase::Relaxation;
    co.scale_factor = controls.tssfdr;
    if (deck_relaxation) co.velocity_factor = controls.drfctr;
    co.estimate_frequency = true;  // the damped settle's damping, and the convergence window's length
    if (damped && co.phase == Phase::Transient)
      result.approximations.push_back("damped settle: no load curve has SIDR 1 or 2, so the transient loads settle the model");
    co.kinetic_damping = kinetic;
    co.inertia_relief = opt.settle_relief != Relief::None && opt.settle_only;
    if (co.inertia_relief) {
      // A model its supports hold through its structure needs no relief,
      // and would have their reactions cancelled by one.
      if (const std::string held = structural_support(model, constraints, couplings.rigid, joints); !held.empty()) {
        co.inertia_relief = false;
        result.settle_relief_withheld = held;
        result.approximations.push_back("settling: no inertia relief, since the model is held where it is: " + held);
      }
    }
    std::string relief_way = "normal to the body loads";
    if (co.inertia_relief && opt.settle_relief == Relief::Driving) {
      if (driving_direction(deck, model, sets, loads, co.relief_along))
        relief_way = fmt::format("along the deck's initial velocity ({:.4g}, {:.4g}, {:.4g})", co.relief_along[0],
                                 co.relief_along[1], co.relief_along[2]);
      else
        relief_way = "normal to the body loads (the deck gives no initial velocity to roll along)";
    }
    if (damped && !kinetic)
      result.approximations.push_back(fmt::format(
          "damped settle: mass-proportional damping at {} of critical for the lowest frequency, estimated each cycle by a "
          "Rayleigh quotient of the displacement",
          opt.damped_settle_fraction));
    double peak = 0, window = 0, window_start = 0, window_residual = 0;
    double ramp_time = std::max(0.0, opt.settle_ramp);
    // Cycles until the settle converges, or until `limit` cycles in all (or
    // DRTERM, where `to_drterm`): a settle that has not converged by then stops.
    auto relax = [&](int64_t limit, bool to_drterm) {
      result.relaxation_converged = false;
      window = window_residual = 0;
      window_start = sim.time();
      const double relax_start = opt.settle_force_tolerance > 0 ? sim.time() : 0.0;  // see the window below
      while (ok) {
        co.damping = damped && !kinetic ? 2 * opt.damped_settle_fraction * sim.frequency_estimate() : 0;
        co.measure_residual = (sim.cycles() + 1) % controls.nrcyck == 0;
        if (!sim.cycle(co)) {
          ok = false;
          fail("dynamic relaxation: " + sim.failure());
          break;
        }
        if (opt.settle_ramp < 0 && sim.cycles() == 1) {
          ramp_time = -opt.settle_ramp * sim.last_step().dt;
          loads.ramp_in_relaxation(ramp_time);
          if (airbags.ramped_in_relaxation()) airbags.ramp_in_relaxation(ramp_time);
        }
        peak = std::max(peak, sim.distortional_kinetic());
        // The measure is the largest kinetic energy since the last check, not
        // the one at the check: a body swinging on its springs passes through
        // zero kinetic energy twice a period, and a check that fell there
        // stopped the block of the settle test 0.5 % off its sag. The window
        // also spans one period of the frequency estimated (a cantilever
        // swinging with a period of 70 NRCYCK passed DRTOL 1e-6 in a window at
        // a turning point, 3 % off its static sag), but at most a quarter of
        // the settle so far: the estimate goes to 0 at rest where nothing but
        // an initial stress loads the model (its internal force vanishes).
        // With a force tolerance a finish stage counts from its own start
        // (from rest, at the deck's own masses, its 20,000 cycles were a fifth
        // of the 45-ft vehicle's period estimate, so its window never
        // closed): a swing in any phase has either kinetic energy or an
        // out-of-balance force, and the window must be clear of both.
        window = std::max(window, sim.distortional_kinetic());
        const double ratio = peak > 0 ? window / peak : 0;
        if (sim.cycles() % controls.nrcyck == 0) {
          RelaxationSample sample{sim.cycles(), sim.time(), window, ratio};
          sample.residual = sim.residual_ratio();
          // Where the motion is: the part with the most kinetic energy.
          const std::vector<double>& pk = sim.energies().part_kinetic;
          if (const auto most = std::max_element(pk.begin(), pk.end()); most != pk.end() && sim.energies().kinetic > 0) {
            sample.leading_part = model.parts[size_t(most - pk.begin())].id;
            sample.leading_share = *most / sim.energies().kinetic;
          }
          result.relaxation.push_back(sample);
          // The largest out-of-balance force of the window, as for the kinetic
          // energy: a swing passes through balance twice a period.
          window_residual = std::max(window_residual, sample.residual);
          const double omega = sim.frequency_estimate();
          const double period =
              std::min(omega > 0 ? 2 * std::numbers::pi / omega : 0.0, 0.25 * (sim.time() - relax_start));
          if (sim.time() - window_start >= period) {
            // Not before a ramp is complete: the loads are still changing.
            // With a force tolerance the out-of-balance force must be small
            // too: an overdamped settle creeps with almost no kinetic energy.
            const bool balanced = opt.settle_force_tolerance <= 0 || window_residual <= opt.settle_force_tolerance;
            if (peak > 0 && ratio < controls.drtol && balanced && sim.time() >= ramp_time) {
              result.relaxation_converged = true;
              break;
            }
            window = 0;
            window_residual = 0;
            window_start = sim.time();
          }
        }
        if ((to_drterm && sim.time() >= controls.drterm) || sim.cycles() >= limit) break;
        if (sim.cycles() % 200 == 0 && !progress(true, ratio, controls.drterm)) {
          result.status = RunResult::Status::Stopped;
          result.stop_reason = "stopped by the progress callback during dynamic relaxation";
          ok = false;
          break;
        }
      }
    };
    relax(opt.settle_cycle_limit, true);
    if (ok && deck_mass) {
      // The finish at the deck's own masses and step: from rest where the
      // scaled settle ended, so that the joints' penalties (RPS m / dt^2)
      // and SOFT 1 contacts carry their loads with the gaps the restart
      // deck's stiffnesses give them.
      // In stages: the step factor falls geometrically to 1, so each stage
      // stiffens the penalties by its ratio squared (1.3 x for a factor of
      // 3), not by the factor's square at once (which left the coarse
      // tractor's steering joints 5 x its weight out of balance). Each stage
      // starts from rest. The stages between share half the cycles; the
      // last, at the deck's own, has the rest to converge in, since its
      // check spans a period of the lowest mode.
      const bool scaled_converged = result.relaxation_converged;
      const int64_t scaled_cycles = sim.cycles();
      constexpr int kStages = 8;
      for (int k = 1; k <= kStages && ok; ++k) {
        const double factor = std::pow(opt.settle_step_factor, 1.0 - double(k) / kStages);
        restore_mass(model, time_step, *deck_mass);
        if (k < kStages) time_step.scale_mass_to(model, factor * first_step);
        sim.stop_next_cycle();
        const int64_t used = sim.cycles() - scaled_cycles;
        relax(k < kStages ? sim.cycles() + opt.settle_finish_cycles / (2 * (kStages - 1))
                          : scaled_cycles + std::max(opt.settle_finish_cycles, used + 1),
              false);
      }
      result.approximations.push_back(fmt::format(
          "settling: the mass-scaled settle ({} cycles, {}) was finished towards the deck's own masses and step, "
          "from rest where it ended, in {} stages of step factor {:.3g} to 1: {} more cycles, {} at the deck's own",
          scaled_cycles, scaled_converged ? "converged" : "not converged", kStages,
          std::pow(opt.settle_step_factor, 1.0 - 1.0 / kStages), sim.cycles() - scaled_cycles,
          result.relaxation_converged ? "converged" : "not converged"));
    }
    result.relaxation_time = sim.time();
    result.relaxation_cycles = sim.cycles();
    result.settle_external_work = sim.energies().external_work;
    // What the restart deck starts under (a ramp's end, not where it stopped).
    loads.body_acceleration(Phase::Transient, 0, result.body_acceleration);
    if (co.inertia_relief) {
      const double* f = sim.relief_force();
      std::copy(f, f + 3, result.settle_relief_force);
      const double held = std::hypot(f[0], f[1], f[2]);
      const double* g = result.body_acceleration;
      const double weight = result.free_mass * std::hypot(g[0], g[1], g[2]);
      result.approximations.push_back(fmt::format(
          "settling with inertia relief {}: every free node and body was given the one acceleration that cancels "
          "the model's net force that way (nothing else holds a vehicle on free wheels along the road); at the end "
          "it cancelled {:.4g}{}, which the restart deck does not have",
          relief_way, held, weight > 0 ? fmt::format(" ({:.3g} of the weight)", held / weight) : std::string()));
    }
    if (opt.settle_only) record_peak_node(sim, result);
    if (opt.capture_state && opt.settle_only) capture_state(Phase::Relaxation);
    if (!result.relaxation_converged && ok)
      result.approximations.push_back(fmt::format(
          "dynamic relaxation did not converge below DRTOL {}{} (stopped at pseudo-time {:.6g} after {} cycles)",
          controls.drtol,
          opt.settle_force_tolerance > 0 ? fmt::format(" with the out-of-balance force below {} of the body loads",
                                                       opt.settle_force_tolerance)
                                         : std::string(),
          sim.time(), sim.cycles()));
    result.settle_frequency = sim.frequency_estimate();
    if (kinetic)
      result.approximations.push_back(fmt::format(
          "kinetic damping (Cundall 1976; Barnes 1999): no viscous damping; each time the kinetic energy fell, every "
          "node stopped where it stood at the step's start and every rigid body at its end, without Barnes' "
          "quadratic correction of the peak's position; {} stops in {} cycles",
          sim.kinetic_stops(), sim.cycles()));
    if (damped && !kinetic)
      result.approximations.push_back(fmt::format(
          "damped settle: the lowest frequency estimated at the end was {:.4g} Hz (in the deck's time unit), so the "
          "damping coefficient was {:.4g}",
          sim.frequency_estimate() / (2 * std::numbers::pi), 2 * opt.damped_settle_fraction * sim.frequency_estimate()));
    // The transient starts at time 0 from the relaxed shape and stresses,
    // at rest apart from the deck's initial velocities.
    model.nodes.v = initial_v;
    model.nodes.omega = initial_omega;
    if (couplings.rigid) rigid.initialise(model.nodes);
    sim.restart_clock();
    sim.reset_external_work();
  }

  Recorder recorder(model, rows, interval);
  recorder.watch(contacts.get());
  sim.on_state = [&](double t) { recorder.maybe_record(t, sim, walls); };
  const int64_t cycles_before = sim.cycles();
  while (ok && !opt.settle_only) {
    if (result.end_time > 0 && sim.time() >= result.end_time * (1 - 1e-12)) break;
    if (controls.end_cycle > 0 && sim.cycles() - cycles_before >= controls.end_cycle) break;
    CycleOptions co;
    co.scale_factor = controls.tssfac;
    if (!sim.cycle(co)) {
      fail(sim.failure());
      break;
    }
    if (first) {
      base_total = sim.energies().total();
      result.initial_dt = sim.last_step().dt;
      result.controlling_element = sim.last_step().controlling_element;
      first = false;
    }
    if ((sim.cycles() - cycles_before) % 200 == 0) {
      Progress p;
      if (opt.progress) {
        p.time = sim.time();
        p.end_time = result.end_time;
        p.dt = sim.dt();
        p.cycle = sim.cycles();
        p.energy_ratio = energy_ratio(false);
        if (!opt.progress(p)) {
          result.status = RunResult::Status::Stopped;
          result.stop_reason = fmt::format("stopped by the progress callback at time {:.6g}", sim.time());
          break;
        }
      }
    }
  }
  recorder.maybe_record(sim.time(), sim, walls, true);
  if (opt.progress) progress(opt.settle_only, 0, result.end_time);

  result.time_reached = sim.time();
  result.cycles = sim.cycles() - cycles_before;
  result.smallest_dt = sim.smallest_dt();
  if (!opt.settle_only) {
    record_peak_node(sim, result);
    loads.body_acceleration(Phase::Transient, sim.time(), result.body_acceleration);
  }
  result.shooting_nodes_checked = shooting_speed > 0 && sim.cycles() > 0;  // Simulation checks every cycle then
  for (const ModelPart& p : model.parts) {
    result.part_ids.push_back(p.id);
    PartSummary s;
    s.id = p.id;
    s.title = p.title;
    s.formulation = p.formulation;
    s.viscous_hourglass = p.viscous_hourglass;
    s.mass = p.mass;
    s.added_mass = p.added_mass;
    s.elements = p.elements;
    if (p.block >= 0)
      for (uint8_t e : model.blocks[size_t(p.block)]->eroded()) s.eroded += e;
    result.parts.push_back(std::move(s));
    if (p.formulation.find("substitut") != std::string::npos || p.formulation.find(" as ") != std::string::npos)
      result.approximations.push_back(fmt::format("part {}: {}", p.id, p.formulation));
  }
  recorder.move_into(result);
  if (contacts) result.contacts = contacts->summaries(model);
  if (opt.capture_state && !opt.settle_only) capture_state(Phase::Transient);
  result.final_node_id = model.resolved.nodes.id;
  result.final_xyz = model.nodes.x;
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace rigkit::solver
