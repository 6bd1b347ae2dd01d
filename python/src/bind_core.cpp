// Python view of the deck core: rigkit.Deck and friends.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <map>

#include "diagnostic_dict.hpp"
#include "registry.hpp"
#include "rigkit/core/check.hpp"
#include "rigkit/core/deck.hpp"
#include "rigkit/core/keyword_text.hpp"
#include "rigkit/core/record_edit.hpp"
#include "rigkit/core/records.hpp"
#include "rigkit/core/reference_index.hpp"
#include "rigkit/core/renumber.hpp"
#include "rigkit/core/writer.hpp"

namespace py = pybind11;
using namespace rigkit;

namespace {

using rigkit::python::diagnostic_dict;


SpaceId need_space(const Deck& d, const std::string& name) {
  SpaceId s = d.schema().space(name);
  if (s == kNoSpace) throw py::value_error("unknown ID space '" + name + "'");
  return s;
}

TableKind element_kind(const std::string& k) {
  if (k == "shell") return TableKind::Shell;
  if (k == "solid") return TableKind::Solid;
  if (k == "beam") return TableKind::Beam;
  if (k == "tshell") return TableKind::Tshell;
  throw py::value_error("element kind must be shell, solid, beam or tshell, not '" + k + "'");
}

// numpy arrays that look at the deck's own storage; `owner` keeps the deck alive.
template <class T>
py::array_t<T> view(std::vector<T>& v, std::vector<py::ssize_t> shape, py::handle owner) {
  std::vector<py::ssize_t> strides(shape.size());
  py::ssize_t s = sizeof(T);
  for (size_t i = shape.size(); i-- > 0;) {
    strides[i] = s;
    s *= shape[i];
  }
  return py::array_t<T>(shape, strides, v.data(), owner);
}

struct KeywordView {
  Deck* deck;
  KeywordRef ref;
};

Value to_value(const py::handle& o) {
  if (o.is_none()) return Value::blank();
  if (py::isinstance<py::bool_>(o)) return Value::of_int(o.cast<bool>() ? 1 : 0);
  if (py::isinstance<py::int_>(o)) return Value::of_int(o.cast<int64_t>());
  if (py::isinstance<py::float_>(o)) return Value::of_real(o.cast<double>());
  if (py::isinstance<py::str>(o)) {
    std::string s = o.cast<std::string>();
    Value v = Value::of_text(s);
    v.param = !s.empty() && (s[0] == '&' || (s.size() > 1 && s[0] == '-' && s[1] == '&'));
    return v;
  }
  // numpy scalars and anything else number-like
  if (py::hasattr(o, "__index__")) return Value::of_int(o.attr("__index__")().cast<int64_t>());
  if (py::hasattr(o, "__float__")) return Value::of_real(o.attr("__float__")().cast<double>());
  throw py::type_error("card values must be int, float, str or None");
}

void bind_core(py::module_& m) {
  m.def("keyword_text", [](const std::string& name, const py::list& cards) {
    std::vector<std::pair<std::string, CardValues>> cs;
    for (const py::handle& item : cards) {
      auto pair = item.cast<py::tuple>();
      if (pair.size() != 2) throw py::value_error("each card is (card_name, {field: value})");
      CardValues vals;
      for (auto [k, v] : pair[1].cast<py::dict>()) vals.emplace_back(k.cast<std::string>(), to_value(v));
      cs.emplace_back(pair[0].cast<std::string>(), std::move(vals));
    }
    return keyword_text(name, cs);
  }, py::arg("name"), py::arg("cards"),
     "Text of a keyword laid out by the schema: keyword_text('NODE', [('node', {'nid': 1, 'x': 0.0})]).");
  m.def("keyword_cards", [](const std::string& name) {
    const KeywordLayout* L = Schema::builtin().layout(name);
    if (!L) throw py::value_error("keyword *" + name + " is not in the schema");
    py::list out;
    for (const CardDef& c : L->cards) {
      py::list fields;
      for (const FieldDef& f : c.fields)
        fields.append(py::make_tuple(f.name, f.type == FieldType::Int ? "I" : f.type == FieldType::Real ? "F" : "A", int(f.width)));
      out.append(py::make_tuple(c.name, fields));
    }
    return out;
  }, py::arg("name"), "The cards of a keyword as the schema lays them out: [(card, [(field, type, width)])].");

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const DeckError& e) {
      py::object cls = py::module_::import("rigkit._errors").attr("DeckError");
      py::list ds;
      for (const Diagnostic& d : e.diagnostics()) {
        py::object obj = py::module_::import("types").attr("SimpleNamespace")(**diagnostic_dict(d));
        ds.append(obj);
      }
      py::object exc = cls(e.what(), ds);
      PyErr_SetObject(cls.ptr(), exc.ptr());
    }
  });

  py::class_<KeywordView>(m, "Keyword", "One keyword block as it stands in its file.")
      .def_property_readonly("name", [](const KeywordView& k) { return k.deck->keyword(k.ref).name; })
      .def_property_readonly("file", [](const KeywordView& k) { return k.deck->files()[k.ref.file].name; })
      .def_property_readonly("line", [](const KeywordView& k) { return k.deck->keyword(k.ref).line; })
      .def_property_readonly("known", [](const KeywordView& k) { return k.deck->keyword(k.ref).layout != nullptr; })
      .def_property_readonly("text", [](const KeywordView& k) { return py::bytes(std::string(k.deck->keyword(k.ref).source)); })
      .def_property_readonly("cards", [](const KeywordView& k) {
        const Keyword& kw = k.deck->keyword(k.ref);
        py::list out;
        for (const Card& c : kw.cards) {
          py::dict d;
          const CardDef& cd = kw.layout->cards[c.def];
          for (size_t f = 0; f < c.values.size() && f < cd.fields.size(); ++f) {
            const Value& v = c.values[f];
            py::object o = py::none();
            if (v.kind == Value::Kind::Int) o = py::int_(v.i);
            else if (v.kind == Value::Kind::Real) o = py::float_(v.r);
            else if (v.kind == Value::Kind::Text) o = py::str(v.text);
            d[py::str(cd.fields[f].name)] = o;
          }
          out.append(d);
        }
        return out;
      })
      .def("__repr__", [](const KeywordView& k) {
        const Keyword& kw = k.deck->keyword(k.ref);
        return "<Keyword *" + kw.name + " at " + k.deck->files()[k.ref.file].name + ":" + std::to_string(kw.line) + ">";
      });

  py::class_<NodeTable>(m, "Nodes", "The deck's nodes; arrays are views of the deck's own storage.")
      .def("__len__", &NodeTable::size)
      .def_property_readonly("xyz", [](py::object self) {
        auto& t = self.cast<NodeTable&>();
        return view(t.xyz, {py::ssize_t(t.size()), 3}, self);
      }, "(N, 3) float64 coordinates, writable, no copy")
      .def_property_readonly("ids", [](py::object self) {
        auto& t = self.cast<NodeTable&>();
        return view(t.id, {py::ssize_t(t.size())}, self);
      }, "node IDs as written (without include-transform offsets)");

  py::class_<ElementTable>(m, "Elements", "Elements of one kind; arrays are views of the deck's storage.")
      .def("__len__", &ElementTable::size)
      .def_property_readonly("ids", [](py::object self) {
        auto& t = self.cast<ElementTable&>();
        return view(t.id, {py::ssize_t(t.size())}, self);
      })
      .def_property_readonly("pids", [](py::object self) {
        auto& t = self.cast<ElementTable&>();
        return view(t.pid, {py::ssize_t(t.size())}, self);
      })
      .def_property_readonly("connectivity", [](py::object self) {
        auto& t = self.cast<ElementTable&>();
        return view(t.conn, {py::ssize_t(t.size()), py::ssize_t(t.stride)}, self);
      }, "(N, stride) node IDs; unused columns are 0");

  py::class_<Deck>(m, "Deck", "An LS-DYNA keyword deck with its include tree, read losslessly.")
      .def_static("load", [](const std::filesystem::path& p, std::vector<std::filesystem::path> dirs) {
        ReadOptions o;
        o.include_dirs = std::move(dirs);
        py::gil_scoped_release release;
        return Deck::load(p, o);
      }, py::arg("path"), py::arg("include_dirs") = std::vector<std::filesystem::path>{},
         "Read a deck from its main file, following includes.")
      .def_static("parse", [](const std::string& text, const std::string& name) {
        py::gil_scoped_release release;
        return Deck::parse(text, name);
      }, py::arg("text"), py::arg("name") = "<memory>", "Read a one-file deck from text (includes are not followed).")
      .def("copy", [](const Deck& d) {
        py::gil_scoped_release release;
        return Deck(d);
      }, "An independent copy: its own bytes, tables and cards (editing one leaves the other as it was).")
      .def("restore", [](Deck& d, const Deck& saved) {
        py::gil_scoped_release release;
        d = saved;
      }, py::arg("saved"),
         "Make this deck what `saved` (an earlier copy) holds: undo edits since. Arrays taken from it before "
         "(nodes.xyz, ...) must be taken again.")
      .def("__copy__", [](const Deck& d) { return Deck(d); })
      .def("__deepcopy__", [](const Deck& d, py::dict) { return Deck(d); }, py::arg("memo"))
      .def_property_readonly("nodes", [](Deck& d) -> NodeTable& { return d.nodes(); }, py::return_value_policy::reference_internal)
      .def("elements", [](Deck& d, const std::string& kind) -> ElementTable& { return d.elements(element_kind(kind)); },
           py::arg("kind"), py::return_value_policy::reference_internal)
      .def_property_readonly("files", [](const Deck& d) {
        py::list out;
        for (const SourceFile& f : d.files()) {
          py::dict x;
          x["path"] = f.path.string();
          x["name"] = f.name;
          x["parent"] = f.parent;
          x["missing"] = f.missing;
          x["transformed"] = f.transform_keyword >= 0;
          x["keywords"] = f.keywords.size();
          out.append(x);
        }
        return out;
      })
      .def("keywords", [](py::object self) {
        Deck& d = self.cast<Deck&>();
        py::list out;
        for (KeywordRef r : d.keywords_in_order())
          if (d.keyword(r).kind == SegmentKind::Keyword) {
            // A keyword view points into the deck: it keeps the deck alive.
            py::object view_obj = py::cast(KeywordView{&d, r});
            py::detail::keep_alive_impl(view_obj, self);
            out.append(view_obj);
          }
        return out;
      }, "Keywords in include order.")
      .def("parts", [](const Deck& d) {
        // Every *PART record in include order, with its effective ID.
        py::list out;
        SpaceId part = d.schema().space("part");
        for (KeywordRef r : d.keywords_in_order()) {
          const Keyword& kw = d.keyword(r);
          if (kw.kind != SegmentKind::Keyword || !kw.layout || kw.layout->base != "PART") continue;
          for (const Record& rec : records_of(d, r)) {
            if (rec.is_blank("pid")) continue;
            py::dict x;
            x["id"] = rec.integer("pid") + d.id_offset(r.file, part);
            x["title"] = rec.text("heading");
            x["secid"] = rec.integer("secid");
            x["mid"] = rec.integer("mid");
            x["keyword"] = keyword_spelling(kw);
            x["file"] = d.files()[r.file].name;
            x["line"] = rec.line();
            out.append(x);
          }
        }
        return out;
      }, "Every *PART in include order: id (with include offsets), title, secid, mid (as written), file, line.")
      .def_property_readonly("parameters", [](const Deck& d) {
        py::dict out;
        for (const Parameter& p : d.parameters()) {
          if (p.type == 'C') out[py::str(p.name)] = p.text;
          else out[py::str(p.name)] = p.value;
        }
        return out;
      })
      .def_property_readonly("read_diagnostics", [](const Deck& d) {
        py::list out;
        for (auto& x : d.read_diagnostics()) out.append(diagnostic_dict(x));
        return out;
      })
      .def("check", [](const Deck& d) {
        CheckReport r;
        {
          py::gil_scoped_release release;
          r = check(d);
        }
        py::dict out;
        py::list items;
        for (auto& x : r.items) items.append(diagnostic_dict(x));
        out["items"] = items;
        out["errors"] = r.errors;
        out["warnings"] = r.warnings;
        out["ok"] = r.ok();
        out["verbatim_keywords"] = r.verbatim_keywords;
        return out;
      }, "Duplicate IDs, dangling references, orphan nodes, missing includes, verbatim keywords.")
      .def("save", [](const Deck& d, const std::filesystem::path& dest) {
        // A folder keeps every file's name; a file name renames the main file.
        static const std::vector<std::string> deck_suffixes = {".k", ".key", ".dyn", ".inc", ".K", ".KEY"};
        bool as_file = !std::filesystem::is_directory(dest) &&
                       std::find(deck_suffixes.begin(), deck_suffixes.end(), dest.extension().string()) != deck_suffixes.end();
        WriteReport r;
        {
          py::gil_scoped_release release;
          r = as_file ? save_tree(d, dest.parent_path().empty() ? "." : dest.parent_path(), dest.filename().string())
                      : save_tree(d, dest);
        }
        std::vector<std::string> files;
        for (auto& f : r.files) files.push_back(f.string());
        return files;
      }, py::arg("dest"),
         "Write the include tree. `dest` a folder: every file keeps its name and place under it; "
         "`dest` a .k/.key file: the main file gets that name, includes go beside it as before. "
         "Returns the paths written, main file first.")
      .def("flatten", [](const Deck& d, const std::filesystem::path& out) {
        py::gil_scoped_release release;
        flatten(d, out);
      }, py::arg("path"), "Write one file with every include inlined.")
      .def("write_fields", [](Deck& d, const py::list& writes) {
        std::vector<FieldWrite> ws;
        for (const py::handle& item : writes) {
          const py::dict w = item.cast<py::dict>();
          FieldWrite fw;
          fw.keyword.file = w["file"].cast<uint32_t>();
          fw.keyword.keyword = w["keyword"].cast<uint32_t>();
          fw.first_card = w["first_card"].cast<uint32_t>();
          fw.field = w["field"].cast<std::string>();
          fw.value = w["value"].cast<double>();
          ws.push_back(std::move(fw));
        }
        return write_fields(d, ws);
      }, py::arg("writes"),
         "Set record fields: each write is {file, keyword, first_card, field, value} (the record whose first card "
         "is card first_card of keyword `keyword` of file `file`). Only changed cards are re-formatted. Returns "
         "one sentence per write that could not be made.")
      .def("render", [](const Deck& d, uint32_t file) {
        if (file >= d.files().size()) throw py::index_error("no such file");
        return py::bytes(render_file(d, file));
      }, py::arg("file") = 0, "The bytes the writer would write for one file of the tree.")
      .def("offset_ids", [](Deck& d, const std::string& space, int64_t offset) {
        RenumberReport r = offset_ids(d, need_space(d, space), offset);
        py::dict out;
        out["definitions"] = r.definitions;
        out["references"] = r.references;
        out["unlinked_parameters"] = r.unlinked_parameters;
        return out;
      }, py::arg("space"), py::arg("offset"), "Add `offset` to every ID of a space and to every reference to it.")
      .def("find", [](const Deck& d, const std::string& space, int64_t id) {
        ReferenceIndex idx(d);
        py::list out;
        for (auto& def : idx.definitions(need_space(d, space), id)) {
          Location w = idx.where(def);
          out.append(py::make_tuple(w.file, w.line, w.keyword));
        }
        return out;
      }, py::arg("space"), py::arg("id"), "Where an entity is defined: [(file, line, keyword)].")
      .def("referencing", [](const Deck& d, const std::string& space, int64_t id) {
        ReferenceIndex idx(d);
        py::list out;
        for (auto& ref : idx.referencing(need_space(d, space), id)) {
          Location w = idx.where(ref);
          out.append(py::make_tuple(w.file, w.line, w.keyword, w.field));
        }
        return out;
      }, py::arg("space"), py::arg("id"), "What references an entity: [(file, line, keyword, field)].")
      .def_property_readonly("spaces", [](const Deck& d) { return d.schema().spaces(); });
}

const rigkit::python::RegisterBinder reg(0, &bind_core);

}  // namespace
