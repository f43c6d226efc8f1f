#pragma once
// A registry of named parts (planners, critics, local planners): the built-in entries in the
// order they were listed, then whatever a program or a test registers. Every tool that lists
// or looks up parts asks a registry, so a new part is one file plus one registration and no
// name list needs editing. Register before use: lookups are safe from several threads, a
// registration running beside them is not.
#include <deque>
#include <string>
#include <string_view>
#include <vector>

#include "usvplan/core/error.hpp"

namespace usvplan {

/// "a, b, c": the one way names are listed in help texts and error messages.
std::string joinNames(const std::vector<std::string>& names);
/// The name within two edits of `key` (Levenshtein), the closest first, or "" when none is
/// that close: for "did you mean ...?".
std::string nearestName(std::string_view key, const std::vector<std::string>& names);

/// Entry: any type with a `std::string name` member.
template <class Entry>
class Registry {
 public:
  /// kind: what an entry is ("global planner"); key: the option or key that names one
  /// ("--planner"), for the error message of an unknown name.
  Registry(std::string kind, std::string key, std::vector<Entry> builtins) : kind_(std::move(kind)), key_(std::move(key)) {
    for (Entry& e : builtins) add(std::move(e));
  }

  /// Adds an entry; throws Error when the name is taken or empty. Returns the stored entry
  /// (references stay valid: entries are never moved).
  const Entry& add(Entry entry) {
    if (entry.name.empty()) throw Error("registering a " + kind_ + " without a name");
    if (find(entry.name) != nullptr) throw Error("a " + kind_ + " named '" + entry.name + "' is registered already");
    entries_.push_back(std::move(entry));
    return entries_.back();
  }
  const Entry* find(const std::string& name) const {
    for (const Entry& e : entries_)
      if (e.name == name) return &e;
    return nullptr;
  }
  /// Throws InputError "unknown <kind> 'x' (known: a, b)" under `key`.
  const Entry& get(const std::string& name) const {
    if (const Entry* e = find(name)) return *e;
    throw InputError("", key_, "unknown " + kind_ + " '" + name + "' (known: " + joinNames(names()) + ")");
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const Entry& e : entries_) out.push_back(e.name);
    return out;
  }
  const std::deque<Entry>& entries() const { return entries_; }
  const std::string& kind() const { return kind_; }

 private:
  std::string kind_, key_;
  std::deque<Entry> entries_;
};

}  // namespace usvplan
