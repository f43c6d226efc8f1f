#pragma once
// Parameters owned by their modules (OMPL's declared planner parameters, Nav2's per-plugin
// namespaces). A module declares its parameter struct once, as a list of rows
//
//     X(C++ type, name, default, unit, min, max, one-line doc)
//
// and USVPLAN_PARAMETERS turns the list into the struct (one field per row, with its default)
// and its table (name, type, unit, range, default, doc), which the scenario loader, `usvplan
// sweep`, `usvplan tune`, `usvplan params`, the Python module and docs/scenario-format.md all
// read. A new tunable is one row. Counts are `int` rows; every other row is a `double`.
//
// Values given by name — a scenario's `planner:` block, a sweep axis, a tuner's candidate —
// travel as ParamValues; a module reads its own struct from them with `Struct::from(values)`,
// and knows nothing of any other module's parameters.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace usvplan {

enum class ParamType { Real, Count };

/// One parameter as the tools see it.
struct ParamInfo {
  std::string name;   ///< the key in the scenario's `planner:` block (unique across groups)
  std::string group;  ///< the owning group, e.g. "sampling", "dwa"
  ParamType type{ParamType::Real};
  double default_value{0};
  std::string unit;   ///< "m", "s", "rad", "Hz", "m/s", or "" for a pure number
  double min{0}, max{0};
  std::string doc;    ///< one line
  bool integer() const { return type == ParamType::Count; }
};

/// A module's parameters: what the catalog lists (docs, `usvplan params`, the loader).
struct ParamGroup {
  std::string name;   ///< e.g. "sampling"
  std::string owner;  ///< who reads it, one line
  std::vector<ParamInfo> params;
};

/// Values given by name. A parameter not given takes its group's default. Sorted by name, so
/// that anything derived from the values (cache keys, listings) is deterministic.
class ParamValues {
 public:
  void set(const std::string& name, double value) { values_[name] = value; }
  std::optional<double> find(const std::string& name) const {
    const auto it = values_.find(name);
    return it == values_.end() ? std::nullopt : std::optional<double>(it->second);
  }
  bool empty() const { return values_.empty(); }
  const std::map<std::string, double>& all() const { return values_; }
  bool operator==(const ParamValues&) const = default;

 private:
  std::map<std::string, double> values_;
};

/// Why `value` cannot be given to `info` (outside [min, max], not a whole number for a count,
/// not finite), or "" when it can.
std::string paramProblem(const ParamInfo& info, double value);
/// The value `values` gives `info`, else its default.
double effectiveValue(const ParamInfo& info, const ParamValues& values);

/// The typed side of one group: reads and writes the struct's fields by row.
template <class Group>
class ParamTable {
 public:
  struct Field {
    ParamInfo info;
    double Group::*real{nullptr};
    int Group::*count{nullptr};
  };

  ParamTable(std::string name, std::string owner, std::vector<Field> fields) : fields_(std::move(fields)) {
    group_.name = std::move(name);
    group_.owner = std::move(owner);
    for (Field& f : fields_) {
      f.info.group = group_.name;
      group_.params.push_back(f.info);
    }
  }

  /// The defaults, overridden by whatever `values` gives this group's parameters (values are
  /// taken as given: the loader and setParameter() have checked them against the table).
  Group from(const ParamValues& values) const {
    Group g;
    for (const Field& f : fields_)
      if (const auto v = values.find(f.info.name)) assign(g, f, *v);
    return g;
  }
  /// Writes every field of `g` into `values` (a struct changed in code becomes named values).
  void store(const Group& g, ParamValues& values) const {
    for (const Field& f : fields_) values.set(f.info.name, f.real ? g.*(f.real) : static_cast<double>(g.*(f.count)));
  }
  const ParamGroup& group() const { return group_; }

 private:
  static void assign(Group& g, const Field& f, double v) {
    if (f.real)
      g.*(f.real) = v;
    else
      g.*(f.count) = static_cast<int>(v);
  }
  std::vector<Field> fields_;
  ParamGroup group_;
};

namespace detail {
template <class G>
typename ParamTable<G>::Field paramRow(double G::*member, const char* name, double def, const char* unit, double lo,
                                       double hi, const char* doc) {
  return {ParamInfo{name, "", ParamType::Real, def, unit, lo, hi, doc}, member, nullptr};
}
template <class G>
typename ParamTable<G>::Field paramRow(int G::*member, const char* name, double def, const char* unit, double lo,
                                       double hi, const char* doc) {
  return {ParamInfo{name, "", ParamType::Count, def, unit, lo, hi, doc}, nullptr, member};
}
}  // namespace detail

}  // namespace usvplan

#define USVPLAN_PARAM_FIELD_(type, name, def, unit, lo, hi, doc) type name{def};
#define USVPLAN_PARAM_ROW_(type, name, def, unit, lo, hi, doc) \
  ::usvplan::detail::paramRow(&Self::name, #name, def, unit, lo, hi, doc),

/// Declares `struct Struct` with one field per row of LIST (a macro taking the row macro X) and
/// its table: `Struct::table()` (the typed table), `Struct::group()` (what the tools list) and
/// `Struct::from(values)`.
#define USVPLAN_PARAMETERS(Struct, group_name, owner_doc, LIST)                                       \
  struct Struct {                                                                                     \
    LIST(USVPLAN_PARAM_FIELD_)                                                                        \
    static const ::usvplan::ParamTable<Struct>& table() {                                             \
      using Self = Struct;                                                                            \
      static const ::usvplan::ParamTable<Struct> t(group_name, owner_doc, {LIST(USVPLAN_PARAM_ROW_)}); \
      return t;                                                                                       \
    }                                                                                                 \
    static const ::usvplan::ParamGroup& group() { return table().group(); }                           \
    static Struct from(const ::usvplan::ParamValues& values) { return table().from(values); }         \
  }
