#pragma once
/// The config schema: each config struct's fields declared once, next to the struct, with
/// unit, allowed range and doc string (the default is the struct's own initialiser).
///
/// A struct `S` declares its fields with a function template found by argument-dependent
/// lookup, in S's namespace:
///
///     template <class V>
///     void fields(V& v, schema::Tag<S>) {
///       v.field("timeout", &S::timeout, {"s", schema::above(0), "longest a reach may last"});
///       v.section("world", &S::world, "the physics world");
///     }
///
/// Visitors walk it: `schema::check` (here) checks a value against every declared range and
/// throws ConfigError naming the field; the experiment's JSON reader and writer, the config
/// reference (docs/config-reference.md) and the Python bindings' field docs walk the same
/// declarations (docs/architecture.md, "The config schema").
///
/// A visitor `V` has these member templates (S the struct, M the member's type):
///   field(key, M S::*, Meta)                      one value: a number, a flag, a file path, a
///                                                 fixed-size list of numbers or of [lower,
///                                                 upper] pairs
///   list(key, M S::*, Meta, min_size, max_size)   a list of whole numbers of varying length
///   choice(key, E S::*, choices, doc)             an enum, spelled by the names in `choices`
///   section(key, M S::*, doc[, unit])             a nested struct with its own fields(); its
///                                                 fields with no unit take `unit`
///   flatten(key, M S::*)                          a nested struct's fields at this level of
///                                                 the file; `key` is its member's name, which
///                                                 the checker's paths keep
///   named_sections(key, std::vector<D> S::*, std::string D::*, doc)
///                                                 one section per element, keyed by its name

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "graspling/common/errors.hpp"

namespace graspling::schema {

/// Names a struct in a fields() call: `fields(v, Tag<S>{})`.
template <class T>
struct Tag {
  using type = T;
};

/// A value's allowed interval: closed or open at either end, unbounded by default. A
/// value outside it, or not finite, is refused.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  bool contains(double v) const {
    return std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  bool bounded_below() const { return lo != -std::numeric_limits<double>::infinity(); }
  bool bounded_above() const { return hi != std::numeric_limits<double>::infinity(); }
  /// "> 0", ">= 0", "[0, 1]", "any": the range alone, for tables.
  std::string text() const {
    auto num = [](double x) {
      std::ostringstream s;
      s.precision(15);
      s << x;
      return s.str();
    };
    if (!bounded_below() && !bounded_above()) return "any";
    if (!bounded_above()) return (lo_open ? "> " : ">= ") + num(lo);
    if (!bounded_below()) return (hi_open ? "< " : "<= ") + num(hi);
    return (lo_open ? "(" : "[") + num(lo) + ", " + num(hi) + (hi_open ? ")" : "]");
  }
  /// "must be > 0 s": the refusal's wording, with the unit.
  std::string describe(std::string_view unit) const {
    if (!bounded_below() && !bounded_above()) return "must be a finite number";
    const std::string t = text();
    std::string out = (t[0] == '[' || t[0] == '(') ? "must be in " + t : "must be " + t;
    if (!unit.empty()) out += " " + std::string(unit);
    return out;
  }
};

constexpr Range any() {
  return {};
}
constexpr Range above(double lo) {
  return {lo, std::numeric_limits<double>::infinity(), true, false};
}
constexpr Range at_least(double lo) {
  return {lo, std::numeric_limits<double>::infinity(), false, false};
}
constexpr Range between(double lo, double hi) {
  return {lo, hi, false, false};
}

/// A field's unit, range and doc string. `unit` is an SI unit ("s", "N m"), a count's name
/// ("trials") or "" for a pure number; nullptr takes the enclosing section's unit (one
/// schedule struct serves noise in rad and a factor).
struct Meta {
  const char* unit = "";
  Range range{};
  const char* doc = "";
};

/// An enum value's name in config files.
template <class E>
struct Choice {
  const char* name;
  E value;
};

namespace detail {

template <class T>
concept Pair = requires(const T& t) {
  { t.lower } -> std::convertible_to<double>;
  { t.upper } -> std::convertible_to<double>;
};
template <class T>
concept Sized = requires(const T& t) {
  t.size();
  t[0];
};

inline std::string number_text(double v) {
  std::ostringstream s;
  s.precision(15);
  s << v;
  return s.str();
}

}  // namespace detail

/// Walks a struct's declared fields over one object, calling the derived visitor's
/// `value(path, T&, Meta)`, `list_value(path, T&, Meta, min, max)`,
/// `choice_value(path, E&, choices, doc)`, `enter(path, doc)` (false: skip the section) and
/// `leave(path)`. `path` is the dotted key below the walk's root ("trial.world.time_step").
template <class Derived>
class Walker {
 public:
  template <class T>
  void walk(T& object) {
    void* saved = object_;
    object_ = &object;
    fields(self(), Tag<T>{});
    object_ = saved;
  }

  template <class S, class M>
  void field(const char* key, M S::*member, Meta meta) {
    if (!meta.unit) meta.unit = unit_;
    self().value(path(key), get(member), meta);
  }
  template <class S, class M>
  void list(const char* key, M S::*member, Meta meta, std::size_t min_size, std::size_t max_size) {
    if (!meta.unit) meta.unit = unit_;
    self().list_value(path(key), get(member), meta, min_size, max_size);
  }
  template <class S, class E, class C>
  void choice(const char* key, E S::*member, const C& choices, const char* doc) {
    self().choice_value(path(key), get(member), choices, doc);
  }
  template <class S, class M>
  void section(const char* key, M S::*member, const char* doc, const char* unit = nullptr) {
    nested(path(key), get(member), doc, unit);
  }
  template <class S, class M>
  void flatten(const char* key, M S::*member) {
    if constexpr (requires { Derived::kFlattenedKeys; }) {
      const std::string saved = prefix_;
      prefix_ = path(key);
      walk(get(member));
      prefix_ = saved;
    } else {
      walk(get(member));
    }
  }
  template <class S, class D>
  void named_sections(const char* key, std::vector<D> S::*member, std::string D::*name,
                      const char* doc) {
    const std::string at = path(key);
    if (!self().enter(at, doc)) return;
    const std::string saved = prefix_;
    prefix_ = at;
    for (D& element : get(member)) nested(path((element.*name).c_str()), element, "", nullptr);
    prefix_ = saved;
    self().leave(at);
  }

 protected:
  std::string path(const char* key) const { return prefix_.empty() ? key : prefix_ + "." + key; }

 private:
  Derived& self() { return static_cast<Derived&>(*this); }
  template <class S, class M>
  M& get(M S::*member) {
    return static_cast<S*>(object_)->*member;
  }
  template <class M>
  void nested(const std::string& at, M& object, const char* doc, const char* unit) {
    if (!self().enter(at, doc)) return;
    const std::string saved_prefix = prefix_;
    const char* saved_unit = unit_;
    prefix_ = at;
    if (unit) unit_ = unit;
    walk(object);
    prefix_ = saved_prefix;
    unit_ = saved_unit;
    self().leave(at);
  }

  void* object_ = nullptr;
  std::string prefix_;
  const char* unit_ = "";
};

/// Checks every declared field of a value against its range (and each choice against its
/// names): ConfigError naming `root.path` ("TrialConfig.world.time_step: must be in [1e-05,
/// 0.01] s, got 0"). Fields the struct does not declare are the struct's own check's.
class Checker : public Walker<Checker> {
 public:
  explicit Checker(std::string root) : root_(std::move(root)) {}
  /// Paths name a flattened struct's member: "TargetSpec.cylinder.radius".
  static constexpr bool kFlattenedKeys = true;

  template <class T>
  void value(const std::string& at, const T& v, const Meta& meta) {
    if constexpr (std::is_same_v<T, bool> || std::is_same_v<T, std::string> ||
                  std::is_same_v<T, std::filesystem::path>) {
      return;
    } else if constexpr (std::is_arithmetic_v<T>) {
      if (!meta.range.contains(double(v)))
        fail(at, meta.range.describe(meta.unit) + ", got " + detail::number_text(double(v)));
    } else if constexpr (detail::Sized<T>) {
      for (std::size_t k = 0; k < std::size_t(v.size()); ++k) {
        const std::string item = at + "[" + std::to_string(k) + "]";
        if constexpr (detail::Pair<std::decay_t<decltype(v[0])>>) {
          const auto& p = v[k];
          if (!meta.range.contains(p.lower) || !meta.range.contains(p.upper))
            fail(item, meta.range.describe(meta.unit) + ", got [" + detail::number_text(p.lower) +
                           ", " + detail::number_text(p.upper) + "]");
          if (p.lower > p.upper)
            fail(item, "lower must be <= upper, got [" + detail::number_text(p.lower) + ", " +
                           detail::number_text(p.upper) + "]");
        } else {
          value(item, v[k], meta);
        }
      }
    } else {
      static_assert(sizeof(T) == 0, "schema::Checker: a field type it cannot check");
    }
  }
  template <class T>
  void list_value(const std::string& at, const T& v, const Meta& meta, std::size_t min_size,
                  std::size_t max_size) {
    if (v.size() < min_size || v.size() > max_size)
      fail(at, "must have " + std::to_string(min_size) + " to " + std::to_string(max_size) +
                   " values, got " + std::to_string(v.size()));
    value(at, v, meta);
  }
  template <class E, class C>
  void choice_value(const std::string& at, const E& v, const C& choices, const char*) {
    for (const auto& c : choices)
      if (c.value == v) return;
    std::string names;
    for (const auto& c : choices) names += (names.empty() ? "" : ", ") + std::string(c.name);
    fail(at, "must be one of " + names + ", got value " + std::to_string(int(v)));
  }
  bool enter(const std::string&, const char*) { return true; }
  void leave(const std::string&) {}

 private:
  [[noreturn]] void fail(const std::string& at, const std::string& what) const {
    throw ConfigError(root_.empty() ? at : root_ + "." + at, what);
  }
  std::string root_;
};

/// Checks `value`'s declared fields; errors name the field as `root.path`.
template <class T>
void check(const T& value, const std::string& root) {
  T copy = value;  // the walk takes a mutable object; configs are small
  Checker c(root);
  c.walk(copy);
}

}  // namespace graspling::schema
