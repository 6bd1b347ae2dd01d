// rigkit._rigkit.run and unsupported_keywords: the solver's entry point for
// Python (the friendly layer and the file writers are python/rigkit/solver/).
// The run releases the GIL; the progress callback takes it back for the
// call. An exception raised by the callback (or a Ctrl-C noticed there)
// stops the run at that cycle and is raised again once run() has returned,
// so the solver always unwinds through its own code, never through Python's.
// Results go out as dicts of float64 / int64 numpy arrays.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "diagnostic_dict.hpp"
#include "registry.hpp"
#include "rigkit/core/deck.hpp"
#include "rigkit/solver/run.hpp"

namespace py = pybind11;
using namespace rigkit;
namespace solver = rigkit::solver;

namespace {

template <class T>
py::array_t<T> to_numpy(const std::vector<T>& v) {
  py::array_t<T> out(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

// (samples, parts) array from one per-part vector per sample; rows shorter
// than `parts` (a solver that did not record part energies) are zero-filled.
py::array_t<double> per_part(const std::vector<solver::EnergySample>& samples, size_t parts,
                             std::vector<double> solver::EnergySample::*member) {
  py::array_t<double> out({static_cast<py::ssize_t>(samples.size()), static_cast<py::ssize_t>(parts)});
  double* p = out.mutable_data();
  std::fill(p, p + samples.size() * parts, 0.0);
  for (size_t s = 0; s < samples.size(); ++s) {
    const std::vector<double>& v = samples[s].*member;
    std::copy_n(v.begin(), std::min(v.size(), parts), p + s * parts);
  }
  return out;
}

py::array_t<double> column(const std::vector<solver::EnergySample>& samples, double solver::EnergySample::*member) {
  py::array_t<double> out(static_cast<py::ssize_t>(samples.size()));
  double* p = out.mutable_data();
  for (size_t s = 0; s < samples.size(); ++s) p[s] = samples[s].*member;
  return out;
}

py::dict energies_dict(const solver::RunResult& r) {
  const auto& e = r.energies;
  py::dict d;
  d["time"] = column(e, &solver::EnergySample::time);
  d["kinetic"] = column(e, &solver::EnergySample::kinetic);
  d["internal"] = column(e, &solver::EnergySample::internal);
  d["hourglass"] = column(e, &solver::EnergySample::hourglass);
  d["damping"] = column(e, &solver::EnergySample::damping);
  d["rigid_wall"] = column(e, &solver::EnergySample::rigid_wall);
  d["external_work"] = column(e, &solver::EnergySample::external_work);
  d["added_mass"] = column(e, &solver::EnergySample::added_mass);
  d["sliding"] = column(e, &solver::EnergySample::sliding);
  for (int k = 0; k < 3; ++k) {
    py::array_t<double> m(static_cast<py::ssize_t>(e.size()));
    for (size_t s = 0; s < e.size(); ++s) m.mutable_data()[s] = e[s].momentum[k];
    d[k == 0 ? "momentum_x" : k == 1 ? "momentum_y" : "momentum_z"] = m;
  }
  py::array_t<double> total(static_cast<py::ssize_t>(e.size()));
  for (size_t s = 0; s < e.size(); ++s) total.mutable_data()[s] = e[s].total();
  d["total"] = total;
  d["part_kinetic"] = per_part(e, r.part_ids.size(), &solver::EnergySample::part_kinetic);
  d["part_internal"] = per_part(e, r.part_ids.size(), &solver::EnergySample::part_internal);
  d["part_hourglass"] = per_part(e, r.part_ids.size(), &solver::EnergySample::part_hourglass);
  return d;
}

py::dict node_dict(const solver::NodeHistory& h) {
  py::dict d;
  d["node_id"] = h.node_id;
  d["time"] = to_numpy(h.time);
  d["x"] = to_numpy(h.x);
  d["y"] = to_numpy(h.y);
  d["z"] = to_numpy(h.z);
  d["vx"] = to_numpy(h.vx);
  d["vy"] = to_numpy(h.vy);
  d["vz"] = to_numpy(h.vz);
  d["ax"] = to_numpy(h.ax);
  d["ay"] = to_numpy(h.ay);
  d["az"] = to_numpy(h.az);
  return d;
}

py::list contacts_list(const solver::RunResult& r) {
  py::list out;
  for (const solver::ContactSummary& c : r.contacts) {
    py::dict x;
    x["id"] = c.id;
    x["title"] = c.title;
    x["keyword"] = c.keyword;
    x["form"] = c.form;
    x["slave_nodes"] = c.slave_nodes;
    x["master_segments"] = c.master_segments;
    x["sorts"] = c.sorts;
    x["active_cycles"] = c.active_cycles;
    x["initial_penetrations"] = c.initial_penetrations;
    x["nodes_moved"] = c.nodes_moved;
    x["largest_initial_penetration"] = c.largest_initial_penetration;
    x["largest_initial_penetration_node"] = c.largest_initial_penetration_node;
    x["tied"] = c.tied;
    x["untied"] = c.untied;
    x["largest_tie_projection"] = c.largest_tie_projection;
    x["peak_energy"] = c.peak_energy;
    x["lowest_energy"] = c.lowest_energy;
    x["soft_stiffness_ratio"] = c.soft_stiffness_ratio;
    x["stuck"] = c.stuck;
    x["seconds"] = c.seconds;
    x["search_seconds"] = c.search_seconds;
    x["edges"] = c.edges;
    x["beams"] = c.beams;
    x["initial_edge_overlaps"] = c.initial_edge_overlaps;
    py::list loads;
    for (const solver::ContactPartLoad& p : c.part_loads) {
      py::dict l;
      l["part"] = p.part_id;
      l["force"] = py::make_tuple(p.force[0], p.force[1], p.force[2]);
      l["at"] = py::make_tuple(p.at[0], p.at[1], p.at[2]);
      loads.append(l);
    }
    x["part_loads"] = loads;
    out.append(x);
  }
  return out;
}

py::list contact_forces_list(const solver::RunResult& r) {
  py::list out;
  for (const solver::ContactForceHistory& h : r.contact_forces) {
    py::dict x;
    x["id"] = h.id;
    x["time"] = to_numpy(h.time);
    x["fx"] = to_numpy(h.fx);
    x["fy"] = to_numpy(h.fy);
    x["fz"] = to_numpy(h.fz);
    x["energy"] = to_numpy(h.energy);
    x["impulse_x"] = to_numpy(h.impulse_x);
    x["impulse_y"] = to_numpy(h.impulse_y);
    x["impulse_z"] = to_numpy(h.impulse_z);
    x["cx"] = to_numpy(h.cx);
    x["cy"] = to_numpy(h.cy);
    x["cz"] = to_numpy(h.cz);
    out.append(x);
  }
  return out;
}

const char* status_name(solver::RunResult::Status s) {
  switch (s) {
    case solver::RunResult::Status::Completed: return "completed";
    case solver::RunResult::Status::Stopped: return "stopped";
    case solver::RunResult::Status::Failed: return "failed";
  }
  return "failed";
}

// Final coordinates with the deck's own TC/RC codes when the rows are the
// deck's node rows (run.hpp: "deck node order"), so that nodesin.k keeps
// the constraints of the *NODE cards it replaces.
py::dict final_state(const Deck& deck, const solver::RunResult& r) {
  const size_t n = r.final_node_id.size();
  py::dict d;
  d["node_id"] = to_numpy(r.final_node_id);
  py::array_t<double> xyz({static_cast<py::ssize_t>(n), py::ssize_t(3)});
  std::fill_n(xyz.mutable_data(), 3 * n, 0.0);
  std::copy_n(r.final_xyz.begin(), std::min(r.final_xyz.size(), 3 * n), xyz.mutable_data());
  d["xyz"] = xyz;
  const NodeTable& nodes = deck.nodes();
  const bool same_rows = nodes.size() == n && nodes.tc.size() == n && nodes.rc.size() == n;
  py::array_t<int64_t> tc(static_cast<py::ssize_t>(n)), rc(static_cast<py::ssize_t>(n));
  for (size_t i = 0; i < n; ++i) {
    tc.mutable_data()[i] = same_rows ? nodes.tc[i] : 0;
    rc.mutable_data()[i] = same_rows ? nodes.rc[i] : 0;
  }
  d["tc"] = tc;
  d["rc"] = rc;
  d["constraints_from_deck"] = same_rows;
  return d;
}

// One dict per item, filled by `fill(item, dict)`: the shape every list
// of records in a result takes.
template <class T, class Fill>
py::list dict_list(const std::vector<T>& items, Fill&& fill) {
  py::list out;
  for (const T& item : items) {
    py::dict x;
    fill(item, x);
    out.append(x);
  }
  return out;
}

// The settled state (RunOptions::capture_state): element states flattened
// into arrays (points[i] rows of stress/plastic_strain/zeta per element, in
// order), the field edits, body loads, airbag and spring states as dicts.
py::dict settled_dict(const solver::SettledState& s) {
  std::vector<int64_t> ids, parts, points, rule;
  std::vector<uint8_t> kind;
  std::vector<double> stress, eps, zeta;
  for (const solver::ElementState& e : s.elements) {
    ids.push_back(e.element_id);
    parts.push_back(e.part_id);
    kind.push_back(uint8_t(e.kind));
    rule.push_back(e.rule);
    points.push_back(int64_t(e.plastic_strain.size()));
    stress.insert(stress.end(), e.stress.begin(), e.stress.end());
    eps.insert(eps.end(), e.plastic_strain.begin(), e.plastic_strain.end());
    if (e.kind == solver::ElementState::Kind::Shell) zeta.insert(zeta.end(), e.zeta.begin(), e.zeta.end());
    else zeta.insert(zeta.end(), e.plastic_strain.size(), 0.0);
  }
  py::dict d;
  d["element_id"] = to_numpy(ids);
  d["part_id"] = to_numpy(parts);
  d["kind"] = to_numpy(kind);  // 0 shell, 1 solid, 2 beam (ElementState::Kind)
  d["rule"] = to_numpy(rule);
  d["points"] = to_numpy(points);
  py::array_t<double> st({static_cast<py::ssize_t>(eps.size()), py::ssize_t(6)});
  std::copy(stress.begin(), stress.end(), st.mutable_data());
  d["stress"] = st;
  d["plastic_strain"] = to_numpy(eps);
  d["zeta"] = to_numpy(zeta);
  d["edits"] = dict_list(s.edits, [](const solver::FieldEdit& e, py::dict& x) {
    x["file"] = e.file;
    x["keyword"] = e.keyword;
    x["first_card"] = e.first_card;
    x["field"] = e.field;
    x["value"] = e.value;
    x["why"] = e.why;
  });
  d["body_loads"] = dict_list(s.body_loads, [](const solver::BodyLoad& b, py::dict& x) {
    x["body"] = b.body_id;
    x["part"] = b.part_id;
    x["force"] = py::make_tuple(b.force[0], b.force[1], b.force[2]);
  });
  d["airbags"] = dict_list(s.airbags, [](const solver::AirbagState& a, py::dict& x) {
    x["id"] = a.id;
    x["pressure"] = a.pressure;
    x["volume"] = a.volume;
    x["initial_volume"] = a.initial_volume;
  });
  d["springs"] = dict_list(s.springs, [](const solver::SpringState& k, py::dict& x) {
    x["element_id"] = k.element_id;
    x["part_id"] = k.part_id;
    x["nodes"] = py::make_tuple(k.node1, k.node2);
    x["force"] = k.force;
    x["deflection"] = k.deflection;
  });
  d["not_kept"] = s.not_kept;
  return d;
}

py::dict relaxation_dict(const solver::RunResult& r) {
  std::vector<int64_t> cycle, leading_part;
  std::vector<double> time, kinetic, ratio, leading_share, residual;
  for (const solver::RelaxationSample& x : r.relaxation) {
    cycle.push_back(x.cycle);
    time.push_back(x.time);
    kinetic.push_back(x.kinetic);
    ratio.push_back(x.ratio);
    leading_part.push_back(x.leading_part);
    leading_share.push_back(x.leading_share);
    residual.push_back(x.residual);
  }
  py::dict d;
  d["cycle"] = to_numpy(cycle);
  d["time"] = to_numpy(time);
  d["kinetic"] = to_numpy(kinetic);
  d["ratio"] = to_numpy(ratio);
  d["leading_part"] = to_numpy(leading_part);
  d["leading_share"] = to_numpy(leading_share);
  d["residual"] = to_numpy(residual);
  return d;
}

py::dict result_dict(const Deck& deck, const solver::RunResult& r) {
  py::dict d;
  d["status"] = status_name(r.status);
  d["stop_reason"] = r.stop_reason;
  d["approximations"] = r.approximations;
  d["skipped"] = r.skipped;
  py::list diagnostics;
  for (const Diagnostic& x : r.diagnostics) diagnostics.append(rigkit::python::diagnostic_dict(x));
  d["diagnostics"] = diagnostics;
  d["end_time"] = r.end_time;
  d["time_reached"] = r.time_reached;
  d["cycles"] = r.cycles;
  d["initial_dt"] = r.initial_dt;
  d["smallest_dt"] = r.smallest_dt;
  d["controlling_element"] = r.controlling_element;
  d["relaxation_converged"] = r.relaxation_converged;
  d["relaxation_time"] = r.relaxation_time;
  d["relaxation_cycles"] = r.relaxation_cycles;
  d["model_mass"] = r.model_mass;
  d["free_mass"] = r.free_mass;
  d["settle_frequency"] = r.settle_frequency;
  d["shooting_nodes_checked"] = r.shooting_nodes_checked;
  d["part_ids"] = to_numpy(r.part_ids);
  py::list parts;
  for (const solver::PartSummary& p : r.parts) {
    py::dict x;
    x["id"] = p.id;
    x["title"] = p.title;
    x["formulation"] = p.formulation;
    x["viscous_hourglass"] = p.viscous_hourglass;
    x["mass"] = p.mass;
    x["added_mass"] = p.added_mass;
    x["elements"] = p.elements;
    x["eroded"] = p.eroded;
    parts.append(x);
  }
  d["parts"] = parts;
  d["energies"] = energies_dict(r);
  py::list nodes;
  for (const solver::NodeHistory& h : r.nodes) nodes.append(node_dict(h));
  d["nodes"] = nodes;
  py::list accelerometers;
  for (const solver::AccelerometerHistory& a : r.accelerometers) {
    py::dict x;
    x["id"] = a.id;
    x["nodes"] = py::make_tuple(a.nodes[0], a.nodes[1], a.nodes[2]);
    accelerometers.append(x);
  }
  d["accelerometers"] = accelerometers;
  py::list walls;
  for (const solver::RigidWallForce& w : r.rigid_walls) {
    py::dict x;
    x["id"] = w.id;
    x["time"] = to_numpy(w.time);
    x["normal_force"] = to_numpy(w.normal_force);
    x["fx"] = to_numpy(w.fx);
    x["fy"] = to_numpy(w.fy);
    x["fz"] = to_numpy(w.fz);
    walls.append(x);
  }
  d["rigid_walls"] = walls;
  d["contacts"] = contacts_list(r);
  d["contact_forces"] = contact_forces_list(r);
  d["final"] = final_state(deck, r);
  d["wall_seconds"] = r.wall_seconds;
  d["relaxation"] = relaxation_dict(r);
  d["settle_ramped"] = r.settle_ramped;
  d["settle_external_work"] = r.settle_external_work;
  d["settle_relief_force"] = std::vector<double>(r.settle_relief_force, r.settle_relief_force + 3);
  d["settle_relief_withheld"] = r.settle_relief_withheld;
  d["peak_node_speed"] = r.peak_node_speed;
  d["peak_node_id"] = r.peak_node_id;
  d["peak_node_part"] = r.peak_node_part;
  d["peak_node_time"] = r.peak_node_time;
  d["body_acceleration"] = py::make_tuple(r.body_acceleration[0], r.body_acceleration[1], r.body_acceleration[2]);
  d["settled"] = settled_dict(r.settled);
  return d;
}

solver::Settle settle_mode(const std::string& name) {
  if (name == "deck") return solver::Settle::AsDeck;
  if (name == "damped") return solver::Settle::Damped;
  if (name == "kinetic") return solver::Settle::Kinetic;
  if (name == "none") return solver::Settle::None;
  throw py::value_error("settle must be 'deck', 'damped', 'kinetic' or 'none', not '" + name + "'");
}

py::dict progress_dict(const solver::Progress& p) {
  py::dict d;
  d["time"] = p.time;
  d["end_time"] = p.end_time;
  d["dt"] = p.dt;
  d["cycle"] = p.cycle;
  d["energy_ratio"] = p.energy_ratio;
  d["relaxing"] = p.relaxing;
  d["relaxation_ratio"] = p.relaxation_ratio;
  return d;
}

solver::RunOptions run_options(double end_time, int threads, bool skip_contact, const std::string& settle,
                               double damped_settle_fraction, double history_interval,
                               std::vector<int64_t> history_nodes) {
  if (threads < 0) throw py::value_error("threads must be 0 (OpenMP default) or more");
  solver::RunOptions o;
  o.end_time = end_time;
  o.threads = threads;
  o.skip_contact = skip_contact;
  o.settle = settle_mode(settle);
  o.damped_settle_fraction = damped_settle_fraction;
  o.history_interval = history_interval;
  o.history_nodes = std::move(history_nodes);
  return o;
}

py::list diagnostics_list(const std::vector<Diagnostic>& ds) {
  py::list out;
  for (const Diagnostic& x : ds) out.append(rigkit::python::diagnostic_dict(x));
  return out;
}

void bind_solver(py::module_& m) {
  m.def(
      "unsupported_keywords",
      [](const Deck& deck, bool skip_contact, const std::string& settle) {
        solver::RunOptions o = run_options(-1, 0, skip_contact, settle, 0.05, -1, {});
        std::vector<Diagnostic> ds;
        {
          py::gil_scoped_release release;
          ds = solver::unsupported_keywords(deck, o);
        }
        return diagnostics_list(ds);
      },
      py::arg("deck"), py::arg("skip_contact") = false, py::arg("settle") = "deck",
      "The keywords a run cannot honour, one diagnostic dict per keyword block (empty: the deck can run).");

  m.def(
      "run",
      [](const Deck& deck, double end_time, int threads, bool skip_contact, const std::string& settle,
         double damped_settle_fraction, double history_interval, std::vector<int64_t> history_nodes,
         py::object progress, bool settle_only, double settle_ramp, bool capture_state, bool initial_velocities,
         double settle_step_factor, int64_t settle_cycle_limit, double settle_force_tolerance,
         int64_t settle_finish_cycles, const std::string& settle_relief) {
        solver::RunOptions o = run_options(end_time, threads, skip_contact, settle, damped_settle_fraction,
                                           history_interval, std::move(history_nodes));
        o.settle_only = settle_only;
        o.settle_ramp = settle_ramp;
        o.settle_step_factor = settle_step_factor;
        if (settle_cycle_limit <= 0) throw py::value_error("settle_cycle_limit must be positive");
        o.settle_cycle_limit = settle_cycle_limit;
        if (!(settle_force_tolerance >= 0)) throw py::value_error("settle_force_tolerance must not be negative");
        o.settle_force_tolerance = settle_force_tolerance;
        if (settle_finish_cycles < 0) throw py::value_error("settle_finish_cycles must not be negative");
        o.settle_finish_cycles = settle_finish_cycles;
        if (settle_relief == "none") o.settle_relief = solver::Relief::None;
        else if (settle_relief == "road") o.settle_relief = solver::Relief::Road;
        else if (settle_relief == "driving") o.settle_relief = solver::Relief::Driving;
        else throw py::value_error("settle_relief must be 'none', 'road' or 'driving', not '" + settle_relief + "'");
        o.capture_state = capture_state;
        o.initial_velocities = initial_velocities;
        // The first Python error raised while the solver runs; it ends the run.
        std::optional<py::error_already_set> failure;
        o.progress = [&](const solver::Progress& p) -> bool {
          py::gil_scoped_acquire hold;
          if (failure) return false;
          try {
            if (PyErr_CheckSignals() != 0) throw py::error_already_set();  // Ctrl-C
            if (progress.is_none()) return true;
            py::object answer = progress(progress_dict(p));
            if (answer.is_none()) return true;  // a callback that returns nothing only watches
            const int truth = PyObject_IsTrue(answer.ptr());
            if (truth < 0) throw py::error_already_set();
            return truth == 1;
          } catch (py::error_already_set& e) {
            failure.emplace(std::move(e));
          } catch (const std::exception& e) {  // a C++ error while building the argument
            PyErr_SetString(PyExc_RuntimeError, e.what());
            failure.emplace();  // takes the error just set
          }
          return false;
        };
        solver::RunResult r;
        {
          py::gil_scoped_release release;
          r = solver::run(deck, o);
        }
        if (failure) throw std::move(*failure);
        return result_dict(deck, r);
      },
      py::arg("deck"), py::arg("end_time") = -1.0, py::arg("threads") = 0, py::arg("skip_contact") = false,
      py::arg("settle") = "deck", py::arg("damped_settle_fraction") = 0.05, py::arg("history_interval") = -1.0,
      py::arg("history_nodes") = std::vector<int64_t>{}, py::arg("progress") = py::none(),
      py::arg("settle_only") = false, py::arg("settle_ramp") = 0.0, py::arg("capture_state") = false,
      py::arg("initial_velocities") = true, py::arg("settle_step_factor") = 0.0,
      py::arg("settle_cycle_limit") = int64_t(2'000'000), py::arg("settle_force_tolerance") = 0.0,
      py::arg("settle_finish_cycles") = int64_t(20'000), py::arg("settle_relief") = "none",
      "Run a deck with the explicit solver (GIL released). progress(dict) is called every few hundred cycles; "
      "returning a false value other than None stops the run (status 'stopped'), raising stops it and "
      "re-raises. Unsupported keywords "
      "raise DeckError listing all of them before the first cycle.");
}

const rigkit::python::RegisterBinder reg(40, &bind_solver);

}  // namespace
