#include "geometry_followers.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "rigkit/core/record_edit.hpp"
#include "rigkit/core/records.hpp"

namespace rigkit::morph::detail {

namespace {

bool starts_with(const std::string& s, std::string_view p) { return s.compare(0, p.size(), p) == 0; }

double max_abs_diff(const Mat3& x, const Mat3& y) {
  double m = 0;
  for (size_t i = 0; i < 9; ++i) m = std::max(m, std::abs(x.a[i] - y.a[i]));
  return m;
}

// Direction `v` turned by `m`, keeping the length of `v`.
Vec3 turn_keeping_length(const Mat3& m, const Vec3& v) {
  const Vec3 w = m * v;
  const double nw = norm(w);
  return nw > 0 ? (norm(v) / nw) * w : v;
}

// For a map that keeps the coordinate axes: the input axis each output axis
// comes from, or false when some axis would be tilted.
bool axis_permutation(const Mat3& l, std::array<int, 3>& from) {
  double big = 0;
  for (double x : l.a) big = std::max(big, std::abs(x));
  const double tiny = 1e-12 * big;
  for (int i = 0; i < 3; ++i) {
    int found = -1;
    for (int j = 0; j < 3; ++j)
      if (std::abs(l(i, j)) > tiny) {
        if (found >= 0) return false;
        found = j;
      }
    if (found < 0) return false;
    from[size_t(i)] = found;
  }
  return true;
}

class Follower {
 public:
  // `per_file` (optional): the map in each file's own frame, for include
  // trees; `refused` (optional): why a file's records cannot follow.
  explicit Follower(FollowContext& ctx, const std::vector<MapTraits>* per_file = nullptr,
                    const std::vector<std::string>* refused = nullptr)
      : ctx_(ctx), per_file_(per_file), refused_(refused), t_(&ctx.traits), l_(ctx.traits.map.linear) {}

  void run() {
    const Schema& schema = ctx_.deck.schema();
    part_space_ = schema.space("part");
    set_part_space_ = schema.space("set_part");
    set_node_space_ = schema.space("set_node");
    for (KeywordRef ref : ctx_.deck.keywords_in_order()) {
      const Keyword& kw = ctx_.deck.keyword(ref);
      if (kw.kind != SegmentKind::Keyword) continue;
      in_file(ref.file);
      if (kw.verbatim()) {
        note_unhandled_free(ref, kw);
        continue;
      }
      const std::string& base = kw.layout->base;
      const bool inertia = kw.layout->field_index("tm") >= 0;
      if (base == "PART" && inertia) each(ref, [&](RecordEdit& e) { part_inertia(e); });
      else if (base == "CONSTRAINED_NODAL_RIGID_BODY" && inertia) each(ref, [&](RecordEdit& e) { nodal_rigid_body(e); });
      else if (base == "INITIAL_VELOCITY_GENERATION") each(ref, [&](RecordEdit& e) { velocity_generation(e); });
      else if (!ctx_.free_items) continue;
      else if (base == "DEFINE_COORDINATE_SYSTEM") each(ref, [&](RecordEdit& e) { coordinate_system(e); });
      else if (base == "DEFINE_COORDINATE_VECTOR") each(ref, [&](RecordEdit& e) { coordinate_vector(e); });
      else if (base == "DEFINE_VECTOR" && kw.layout->field_index("xt") >= 0) each(ref, [&](RecordEdit& e) { vector(e); });
      else if (base == "RIGIDWALL_PLANAR") each(ref, [&](RecordEdit& e) { rigid_wall(e); });
      else if (base == "DEFINE_BOX") each(ref, [&](RecordEdit& e) { box(e); });
      else note_unhandled_free(ref, kw);
    }
  }

 private:
  // The map as the records of `file` see it, and the file's ID offsets.
  void in_file(uint32_t file) {
    file_ = file;
    t_ = per_file_ && file < per_file_->size() ? &(*per_file_)[file] : &ctx_.traits;
    l_ = t_->map.linear;
  }

  // An ID field of a record as an effective ID (its file's include offset added).
  int64_t effective(const Record& rec, std::string_view field, SpaceId space) const {
    const int64_t id = rec.integer(field);
    return id == 0 || space == kNoSpace ? id : id + ctx_.deck.id_offset(file_, space);
  }

  template <class Fn>
  void each(KeywordRef ref, Fn&& fn) {
    for (const Record& rec : records_of(ctx_.deck, ref)) {
      RecordEdit edit(ctx_.deck, rec);
      fn(edit);
    }
  }

  void cannot(const Record& rec, std::string_view field, const std::string& why) {
    ctx_.report.not_followed.push_back({Severity::Warning, "not-followed", rec.where(field), why});
  }

  // Writes the edit, or reports why it could not be; counts it when it moved.
  void commit(RecordEdit& e, size_t& counter) {
    if (refused_ && file_ < refused_->size() && !(*refused_)[file_].empty()) {
      cannot(e.record(), "", "keeps its old values: " + (*refused_)[file_]);
      return;
    }
    std::string why;
    if (e.commit(why)) ++counter;
    else cannot(e.record(), "", "keeps its old values: " + why);
  }

  // Keywords of geometry this version does not transform, said once each
  // when the selection would have moved them.
  void note_unhandled_free(KeywordRef ref, const Keyword& kw) {
    if (!ctx_.free_items) return;
    const bool geometric = starts_with(kw.name, "RIGIDWALL_") || starts_with(kw.name, "DEFINE_BOX") ||
                           (starts_with(kw.name, "DEFINE_COORDINATE") && kw.name.find("NODES") == std::string::npos);
    if (!geometric) return;
    ctx_.report.not_followed.push_back({Severity::Warning, "not-followed", ctx_.deck.where(ref),
                                        keyword_spelling(kw) + " is not transformed by this version: check its geometry"});
  }

  // Centre of gravity, tensor or local axes, mass and initial velocities of
  // *PART_INERTIA and CNRB _INERTIA (the same fields in both).
  void inertia(RecordEdit& e, std::string_view cid_field, size_t& counter) {
    const Record& rec = e.record();
    const bool local = rec.integer("ircs") == 1;
    if (local && rec.integer(cid_field) != 0) {
      cannot(rec, cid_field, "keeps its old values: the inertia tensor is given in coordinate system " +
                                 std::to_string(rec.integer(cid_field)));
      return;
    }
    if (rec.integer("nodeid") == 0) e.set("xc", "yc", "zc", t_->map.point(e.vec("xc", "yc", "zc")));
    if (l_.a != Mat3::identity().a) {
      Mat3 tensor = Mat3::symmetric(e.real("ixx"), e.real("ixy"), e.real("ixz"), e.real("iyy"), e.real("iyz"), e.real("izz"));
      Mat3 q = Mat3::identity(), q_new = Mat3::identity();  // local -> global axes, before and after
      if (local) {
        const Vec3 xl = e.vec("xl", "yl", "zl"), lip = e.vec("xlip", "ylip", "zlip");
        if (!local_axes(xl, lip, q) || !local_axes(l_ * xl, l_ * lip, q_new)) {
          cannot(rec, "xl", "keeps its old values: IRCS=1 needs a local x axis and an in-plane vector not parallel to it");
          return;
        }
        e.set("xl", "yl", "zl", turn_keeping_length(l_, xl));
        e.set("xlip", "ylip", "zlip", turn_keeping_length(l_, lip));
      }
      const MassAndInertia after = transform_mass_and_inertia(l_, e.real("tm"), q * tensor * q.transposed());
      const Mat3 t = q_new.transposed() * after.inertia * q_new;
      e.set("ixx", t(0, 0));
      e.set("ixy", t(0, 1));
      e.set("ixz", t(0, 2));
      e.set("iyy", t(1, 1));
      e.set("iyz", t(1, 2));
      e.set("izz", t(2, 2));
      if (!t_->rigid) e.set("tm", after.mass);
      if (t_->rigid) {
        e.set("vtx", "vty", "vtz", l_ * e.vec("vtx", "vty", "vtz"));
        e.set("vrx", "vry", "vrz", l_ * e.vec("vrx", "vry", "vrz"));
      }
    }
    commit(e, counter);
  }

  static bool local_axes(const Vec3& xl, const Vec3& lip, Mat3& q) {
    const Vec3 zl = cross(xl, lip);
    if (!(norm(xl) > 0) || !(norm(zl) > 0)) return false;
    const Vec3 e1 = (1 / norm(xl)) * xl, e3 = (1 / norm(zl)) * zl;
    q = Mat3::from_columns(e1, cross(e3, e1), e3);
    return true;
  }

  void part_inertia(RecordEdit& e) {
    const int64_t pid = effective(e.record(), "pid", part_space_);
    if (ctx_.selection.has_whole_part(pid)) {
      inertia(e, "cid", ctx_.report.part_inertias);
    } else if (ctx_.selection.has_part(pid)) {
      cannot(e.record(), "pid", "part " + std::to_string(pid) +
                                    " is only partly selected: its *PART_INERTIA keeps its centre and tensor");
    }
  }

  // How much of a node set the selection holds: all, some or none; nullopt
  // when the set cannot be expanded.
  enum class Cover { None, Some, All };
  std::optional<Cover> node_set_cover(int64_t sid) const {
    const SetMembers* m = ctx_.sets.node_set(sid);
    if (!m || !m->expandable) return std::nullopt;
    size_t in = 0;
    for (int64_t nid : m->ids)
      if (auto r = ctx_.deck.nodes().find(nid); r && ctx_.node_selected[*r]) ++in;
    return in == 0 ? Cover::None : in == m->ids.size() ? Cover::All : Cover::Some;
  }

  void nodal_rigid_body(RecordEdit& e) {
    const Record& rec = e.record();
    if (ctx_.selection.has_whole_part(effective(rec, "pid", part_space_))) {
      inertia(e, "cid2", ctx_.report.nodal_rigid_bodies);
      return;
    }
    auto cover = node_set_cover(effective(rec, "nsid", set_node_space_));
    if (!cover) {
      cannot(rec, "nsid", "node set " + std::to_string(rec.integer("nsid")) +
                              " cannot be expanded: whether this rigid body moves is not known, its inertia keeps its values");
    } else if (*cover == Cover::All) {
      inertia(e, "cid2", ctx_.report.nodal_rigid_bodies);
    } else if (*cover == Cover::Some) {
      cannot(rec, "nsid", "the rigid body's nodes are only partly selected: its inertia keeps its centre and tensor");
    }
  }

  void velocity_generation(RecordEdit& e) {
    const Record& rec = e.record();
    const int64_t styp = rec.integer("styp", 1);
    const int64_t id =
        effective(rec, "id", styp == 2 ? part_space_ : styp == 1 ? set_part_space_ : styp == 3 ? set_node_space_ : kNoSpace);
    bool owned = false;
    if (styp == 2) {
      owned = ctx_.selection.has_whole_part(id);
    } else if (styp == 1) {
      const SetMembers* m = ctx_.sets.part_set(id);
      if (!m || !m->expandable) {
        cannot(rec, "id", "part set " + std::to_string(id) + " cannot be expanded: the rotation axis keeps its values");
        return;
      }
      owned = !m->ids.empty() && std::all_of(m->ids.begin(), m->ids.end(),
                                             [&](int64_t pid) { return ctx_.selection.has_whole_part(pid); });
    } else if (styp == 3) {
      auto cover = node_set_cover(id);
      if (!cover) {
        cannot(rec, "id", "node set " + std::to_string(id) + " cannot be expanded: the rotation axis keeps its values");
        return;
      }
      owned = *cover == Cover::All;
    }
    if (!owned) return;
    if (rec.integer("icid") != 0) {
      cannot(rec, "icid", "keeps its old values: the velocities are given in coordinate system " +
                              std::to_string(rec.integer("icid")));
      return;
    }
    e.set("xc", "yc", "zc", t_->map.point(e.vec("xc", "yc", "zc")));
    e.set("nx", "ny", "nz", turn_keeping_length(l_, e.vec("nx", "ny", "nz")));
    if (t_->rigid) e.set("vx", "vy", "vz", l_ * e.vec("vx", "vy", "vz"));
    commit(e, ctx_.report.initial_velocities);
  }

  void coordinate_system(RecordEdit& e) {
    if (e.integer("cidl") != 0) {
      cannot(e.record(), "cidl", "keeps its old values: its points are given in coordinate system " +
                                     std::to_string(e.integer("cidl")));
      return;
    }
    const Affine& m = t_->map;
    e.set("xo", "yo", "zo", m.point(e.vec("xo", "yo", "zo")));
    e.set("xl", "yl", "zl", m.point(e.vec("xl", "yl", "zl")));
    e.set("xp", "yp", "zp", m.point(e.vec("xp", "yp", "zp")));
    commit(e, ctx_.report.coordinate_systems);
  }

  void coordinate_vector(RecordEdit& e) {
    e.set("xx", "yx", "zx", turn_keeping_length(l_, e.vec("xx", "yx", "zx")));
    e.set("xv", "yv", "zv", turn_keeping_length(l_, e.vec("xv", "yv", "zv")));
    commit(e, ctx_.report.coordinate_systems);
  }

  void vector(RecordEdit& e) {
    if (e.integer("cid") != 0) {
      cannot(e.record(), "cid", "keeps its old values: its points are given in coordinate system " +
                                    std::to_string(e.integer("cid")));
      return;
    }
    const Affine& m = t_->map;
    e.set("xt", "yt", "zt", m.point(e.vec("xt", "yt", "zt")));
    e.set("xh", "yh", "zh", m.point(e.vec("xh", "yh", "zh")));
    commit(e, ctx_.report.vectors);
  }

  // The wall is the plane through the tail with the normal tail -> head; the
  // normal turns as normals do (inverse transpose) and keeps its length.
  void rigid_wall(RecordEdit& e) {
    const Affine& m = t_->map;
    const Vec3 tail = e.vec("xt", "yt", "zt"), head = e.vec("xh", "yh", "zh");
    const Vec3 new_tail = m.point(tail);
    e.set("xt", "yt", "zt", new_tail);
    e.set("xh", "yh", "zh", new_tail + turn_keeping_length(t_->normal_map, head - tail));
    if (e.present("xhev")) {
      if (!t_->uniform) {
        cannot(e.record(), "lenl", "keeps its old values: a finite wall stays rectangular only under rigid motions and uniform scales");
        return;
      }
      const double s = *t_->uniform;
      e.set("xhev", "yhev", "zhev", new_tail + (l_ * (e.vec("xhev", "yhev", "zhev") - tail)));
      e.set("lenl", s * e.real("lenl"));
      e.set("lenm", s * e.real("lenm"));
    }
    if (e.present("d1") && e.integer("node1") == 0 && e.integer("node2") == 0)
      e.set("d1", "d2", "d3", turn_keeping_length(l_, e.vec("d1", "d2", "d3")));
    commit(e, ctx_.report.rigid_walls);
  }

  void box(RecordEdit& e) {
    const Affine& m = t_->map;
    if (e.present("xx")) {  // _LOCAL: bounds in local axes about the origin (CX, CY, CZ)
      if (!t_->uniform) {
        cannot(e.record(), "xx", "keeps its old values: a local box follows only rigid motions and uniform scales");
        return;
      }
      const double s = *t_->uniform;
      e.set("xx", "yx", "zx", turn_keeping_length(l_, e.vec("xx", "yx", "zx")));
      e.set("xv", "yv", "zv", turn_keeping_length(l_, e.vec("xv", "yv", "zv")));
      e.set("cx", "cy", "cz", m.point(e.vec("cx", "cy", "cz")));
      for (const char* f : {"xmn", "xmx", "ymn", "ymx", "zmn", "zmx"}) e.set(f, s * e.real(f));
      commit(e, ctx_.report.boxes);
      return;
    }
    std::array<int, 3> from{};
    if (!axis_permutation(l_, from)) {
      cannot(e.record(), "boxid", "keeps its old values: the map tilts the coordinate axes and an axis-aligned box cannot follow");
      return;
    }
    static const char* lo_names[] = {"xmn", "ymn", "zmn"};
    static const char* hi_names[] = {"xmx", "ymx", "zmx"};
    std::array<double, 3> lo{}, hi{};
    for (size_t i = 0; i < 3; ++i) {
      const size_t j = size_t(from[i]);
      const double f = l_(int(i), int(j));
      const double a = f * e.real(lo_names[j]) + m.shift[i], b = f * e.real(hi_names[j]) + m.shift[i];
      lo[i] = std::min(a, b);
      hi[i] = std::max(a, b);
    }
    for (size_t i = 0; i < 3; ++i) {
      e.set(lo_names[i], lo[i]);
      e.set(hi_names[i], hi[i]);
    }
    commit(e, ctx_.report.boxes);
  }

  FollowContext& ctx_;
  const std::vector<MapTraits>* per_file_;
  const std::vector<std::string>* refused_;
  const MapTraits* t_;
  Mat3 l_;
  uint32_t file_ = 0;
  SpaceId part_space_ = kNoSpace, set_part_space_ = kNoSpace, set_node_space_ = kNoSpace;
};

}  // namespace

MapTraits map_traits(const Affine& map) {
  MapTraits t;
  t.map = map;
  const Mat3& l = map.linear;
  const double det = l.determinant();
  const Mat3 ltl = l.transposed() * l;
  t.rigid = max_abs_diff(ltl, Mat3::identity()) < 1e-12 && det > 0;
  const double s = std::cbrt(det);
  if (det > 0 && max_abs_diff(ltl, (s * s) * Mat3::identity()) < 1e-12 * s * s) t.uniform = t.rigid ? 1.0 : s;
  t.normal_map = det != 0 ? l.inverse().transposed() : Mat3::identity();
  return t;
}

void follow_geometry(FollowContext& ctx) {
  Follower(ctx).run();
  follow_initial_stresses(ctx, nullptr, nullptr);
}

void follow_geometry_in_file_frames(FollowContext& ctx, const std::vector<MapTraits>& per_file,
                                    const std::vector<std::string>& refused) {
  Follower(ctx, &per_file, &refused).run();
  follow_initial_stresses(ctx, &per_file, &refused);
}

}  // namespace rigkit::morph::detail
