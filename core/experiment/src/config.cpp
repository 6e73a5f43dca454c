#include "graspling/experiment/config.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <type_traits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "graspling/common/errors.hpp"

namespace graspling::experiment {

using Json = nlohmann::ordered_json;

namespace {

template <class T>
struct FixedSize : std::false_type {};
template <class T, std::size_t N>
struct FixedSize<std::array<T, N>> : std::true_type {
  using value_type = T;
  static constexpr std::size_t size = N;
};
template <int N, int Options, int MaxRows, int MaxCols>
struct FixedSize<Eigen::Matrix<double, N, 1, Options, MaxRows, MaxCols>> : std::true_type {
  using value_type = double;
  static constexpr std::size_t size = std::size_t(N);
};

// Walks the config schema once per use: writing every declared field to JSON, or reading the
// fields a JSON object has (type and range checked, unknown keys refused), with full key
// paths.
class Binder : public schema::Walker<Binder> {
 public:
  enum class Mode { write, read };
  Binder(Mode mode, Json* root, std::string source) : mode_(mode), source_(std::move(source)) {
    stack_.push_back({root, {}});
  }

  bool enter(const std::string& at, const char*) {
    const std::string k = leaf(at);
    Json* parent = top().node;
    Json* child = nullptr;
    if (mode_ == Mode::write) {
      (*parent)[k] = Json::object();
      child = &(*parent)[k];
    } else {
      top().seen.insert(k);
      auto it = parent->find(k);
      if (it == parent->end()) return false;  // the whole section keeps its defaults
      if (!it->is_object()) fail(at, "must be an object of keys, got " + kind(*it));
      child = &*it;
    }
    stack_.push_back({child, {}});
    return true;
  }
  void leave(const std::string& at) {
    if (mode_ == Mode::read) refuse_unknown(at);
    stack_.pop_back();
  }
  /// After the walk: refuses keys of the top level that nothing read.
  void finish() {
    if (mode_ == Mode::read) refuse_unknown("");
  }

  template <class T>
  void value(const std::string& at, T& v, const schema::Meta& meta) {
    if constexpr (std::is_same_v<T, bool>) {
      if (mode_ == Mode::write) return put(at, v);
      if (const Json* j = find(at)) {
        if (!j->is_boolean()) fail(at, "must be true or false, got " + kind(*j));
        v = j->get<bool>();
      }
    } else if constexpr (std::is_arithmetic_v<T>) {
      if (mode_ == Mode::write) return put(at, v);
      if (const Json* j = find(at)) v = number<T>(at, *j, meta);
    } else if constexpr (std::is_same_v<T, std::filesystem::path>) {
      if (mode_ == Mode::write) return put(at, v.string());
      if (const Json* j = find(at)) {
        if (!j->is_string()) fail(at, "must be a file path (a string), got " + kind(*j));
        v = j->get<std::string>();
      }
    } else if constexpr (FixedSize<T>::value) {
      using E = typename FixedSize<T>::value_type;
      constexpr std::size_t n = FixedSize<T>::size;
      if constexpr (std::is_same_v<E, body::Range>) {
        ranges(at, v, meta);
      } else if constexpr (std::is_same_v<E, int>) {
        ints(at, v, meta, n, n);
      } else {
        static_assert(std::is_same_v<E, double>, "config: a list type the binder cannot read");
        numbers(at, v, meta, n);
      }
    } else {
      static_assert(sizeof(T) == 0, "config: a field type the binder cannot read");
    }
  }
  template <class T>
  void list_value(const std::string& at, T& v, const schema::Meta& meta, std::size_t min_size,
                  std::size_t max_size) {
    ints(at, v, meta, min_size, max_size);
  }
  template <class E, class C>
  void choice_value(const std::string& at, E& v, const C& choices, const char*) {
    if (mode_ == Mode::write) {
      for (const auto& c : choices)
        if (c.value == v) put(at, c.name);
      return;
    }
    const Json* j = find(at);
    if (!j) return;
    std::string all;
    for (const auto& c : choices)
      all += std::string(all.empty() ? "" : ", ") + "\"" + c.name + "\"";
    if (j->is_string())
      for (const auto& c : choices)
        if (j->get<std::string>() == c.name) {
          v = c.value;
          return;
        }
    fail(at, "must be one of " + all + ", got " + j->dump());
  }

 private:
  struct Frame {
    Json* node;
    std::set<std::string> seen;
  };
  Frame& top() { return stack_.back(); }
  static std::string leaf(const std::string& at) {
    const auto dot = at.rfind('.');
    return dot == std::string::npos ? at : at.substr(dot + 1);
  }
  template <class T>
  void put(const std::string& at, const T& v) {
    (*top().node)[leaf(at)] = v;
  }
  const Json* find(const std::string& at) {
    const std::string k = leaf(at);
    top().seen.insert(k);
    auto it = top().node->find(k);
    return it == top().node->end() ? nullptr : &*it;
  }

  template <class T>
  T number(const std::string& at, const Json& j, const schema::Meta& meta) const {
    const std::string range = meta.range.describe(meta.unit);
    if (!j.is_number()) fail(at, "must be a number, got " + kind(j));
    if constexpr (std::is_integral_v<T>) {
      if (!j.is_number_integer() && !j.is_number_unsigned())
        fail(at, "must be a whole number, got " + j.dump());
      if constexpr (std::is_unsigned_v<T>) {
        if (!j.is_number_unsigned() && j.get<std::int64_t>() < 0)
          fail(at, "must be >= 0, got " + j.dump());
        const auto u = j.get<std::uint64_t>();
        if (u > std::numeric_limits<T>::max() || !meta.range.contains(double(u)))
          fail(at, range + ", got " + j.dump());
        return T(u);
      } else {
        if (j.is_number_unsigned() &&
            j.get<std::uint64_t>() > std::uint64_t(std::numeric_limits<std::int64_t>::max()))
          fail(at, range + ", got " + j.dump());
        const auto i = j.get<std::int64_t>();
        if (i < std::numeric_limits<T>::min() || i > std::numeric_limits<T>::max() ||
            !meta.range.contains(double(i)))
          fail(at, range + ", got " + j.dump());
        return T(i);
      }
    } else {
      const double v = j.get<double>();
      if (!meta.range.contains(v)) fail(at, range + ", got " + j.dump());
      return T(v);
    }
  }

  template <class V>  // a fixed-size list of numbers: an Eigen vector or a std::array<double, N>
  void numbers(const std::string& at, V& value, const schema::Meta& meta, std::size_t n) {
    if (mode_ == Mode::write) {
      Json a = Json::array();
      for (std::size_t k = 0; k < n; ++k) a.push_back(value[k]);
      return put(at, a);
    }
    const Json* j = find(at);
    if (!j) return;
    const std::string expect = "a list of " + std::to_string(n) + " numbers";
    if (!j->is_array() || j->size() != n) fail(at, "must be " + expect + ", got " + j->dump());
    V got = value;
    for (std::size_t k = 0; k < n; ++k) {
      const Json& e = (*j)[k];
      if (!e.is_number()) fail(at, "must be " + expect + ", got " + j->dump());
      if (!meta.range.contains(e.get<double>()))
        fail(at + "[" + std::to_string(k) + "]",
             meta.range.describe(meta.unit) + ", got " + e.dump());
      got[k] = e.get<double>();
    }
    value = got;
  }

  template <class Seq>  // std::array<int, N> or std::vector<int>
  void ints(const std::string& at, Seq& value, const schema::Meta& meta, std::size_t min_size,
            std::size_t max_size) {
    if (mode_ == Mode::write) {
      Json a = Json::array();
      for (int v : value) a.push_back(v);
      return put(at, a);
    }
    const Json* j = find(at);
    if (!j) return;
    const std::string expect = min_size == max_size
                                   ? "a list of " + std::to_string(min_size) + " whole numbers"
                                   : "a list of " + std::to_string(min_size) + " to " +
                                         std::to_string(max_size) + " whole numbers";
    if (!j->is_array() || j->size() < min_size || j->size() > max_size)
      fail(at, "must be " + expect + ", got " + j->dump());
    std::vector<int> got;
    for (std::size_t k = 0; k < j->size(); ++k) {
      const Json& e = (*j)[k];
      if (!e.is_number_integer()) fail(at, "must be " + expect + ", got " + j->dump());
      if (!meta.range.contains(double(e.get<std::int64_t>())))
        fail(at + "[" + std::to_string(k) + "]",
             meta.range.describe(meta.unit) + ", got " + e.dump());
      got.push_back(int(e.get<std::int64_t>()));
    }
    if constexpr (std::is_same_v<Seq, std::vector<int>>)
      value = got;
    else
      for (std::size_t k = 0; k < got.size(); ++k) value[k] = got[k];
  }

  /// A list of [lower, upper] pairs, e.g. motor sub-ranges; each pair must have lower <= upper.
  template <std::size_t N>
  void ranges(const std::string& at, std::array<body::Range, N>& value, const schema::Meta& meta) {
    if (mode_ == Mode::write) {
      Json a = Json::array();
      for (const auto& r : value) a.push_back({r.lower, r.upper});
      return put(at, a);
    }
    const Json* j = find(at);
    if (!j) return;
    const std::string expect = "a list of " + std::to_string(N) + " [lower, upper] pairs";
    if (!j->is_array() || j->size() != N) fail(at, "must be " + expect + ", got " + j->dump());
    std::array<body::Range, N> got{};
    for (std::size_t k = 0; k < N; ++k) {
      const Json& e = (*j)[k];
      const std::string item = at + "[" + std::to_string(k) + "]";
      if (!e.is_array() || e.size() != 2 || !e[0].is_number() || !e[1].is_number())
        fail(item, "must be a [lower, upper] pair of numbers, got " + e.dump());
      got[k] = {e[0].get<double>(), e[1].get<double>()};
      if (!meta.range.contains(got[k].lower) || !meta.range.contains(got[k].upper))
        fail(item, meta.range.describe(meta.unit) + ", got " + e.dump());
      if (got[k].lower > got[k].upper) fail(item, "lower must be <= upper, got " + e.dump());
    }
    value = got;
  }

  void refuse_unknown(const std::string& at) {
    for (auto it = top().node->begin(); it != top().node->end(); ++it)
      if (!top().seen.count(it.key()))
        fail(at.empty() ? it.key() : at + "." + it.key(), "unknown key" + suggestion(it.key()));
  }
  static std::string kind(const Json& j) {
    if (j.is_null()) return "null";
    if (j.is_boolean()) return "a boolean (" + j.dump() + ")";
    if (j.is_number()) return "a number (" + j.dump() + ")";
    if (j.is_string()) return "a string (" + j.dump() + ")";
    if (j.is_array()) return "a list";
    return "an object";
  }
  // The key that replaced a renamed one, why a removed one went, or the known key of the
  // current section that an unknown one looks like a typo of.
  std::string suggestion(const std::string& key) {
    struct Renamed {
      const char* old_key;
      const char* new_key;
      const char* how;
    };
    static constexpr Renamed kRenamed[] = {
        {"grace_steps", "grace_time", "in seconds: 20 steps at 1 ms are 0.02"},
    };
    static constexpr const char* kRemoved[] = {
        "noise_bound",  "item_location", "noise_competence_radius", "noise_near", "novelty_noise",
        "novelty_from", "novelty_to"};
    const auto& seen = top().seen;
    for (const Renamed& r : kRenamed)
      if (key == r.old_key && seen.count(r.new_key))
        return std::string(" (renamed \"") + r.new_key + "\", " + r.how + ")";
    if (seen.count("noise_clock"))  // Stage 1's section
      for (const char* r : kRemoved)
        if (key == r)
          return " (a Stage 1 option that was removed: measured no better than off; "
                 "docs/experiment.md, \"Removed options\")";
    std::string best;
    std::size_t best_d = 3;
    for (const auto& k : seen) {
      // Levenshtein distance, small strings.
      std::vector<std::size_t> prev(k.size() + 1), cur(k.size() + 1);
      for (std::size_t b = 0; b <= k.size(); ++b) prev[b] = b;
      for (std::size_t a = 1; a <= key.size(); ++a) {
        cur[0] = a;
        for (std::size_t b = 1; b <= k.size(); ++b)
          cur[b] = std::min(
              {prev[b] + 1, cur[b - 1] + 1, prev[b - 1] + (key[a - 1] == k[b - 1] ? 0 : 1)});
        std::swap(prev, cur);
      }
      if (prev[k.size()] < best_d) {
        best_d = prev[k.size()];
        best = k;
      }
    }
    return best.empty() ? "" : " (did you mean \"" + best + "\"?)";
  }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw ConfigError(key, what + " (in " + source_ + ")");
  }
  Mode mode_;
  std::string source_;
  std::vector<Frame> stack_;
};

// Writes the config reference: one table per section, each declared field with its default
// (the experiment's, as a config file spells it), unit, range and meaning.
class Reference : public schema::Walker<Reference> {
 public:
  Reference() { sections_.push_back({"", "The run", {}}); }

  bool enter(const std::string& at, const char* doc) {
    open_.push_back(sections_.size());
    sections_.push_back({at, doc, {}});
    return true;
  }
  void leave(const std::string&) { open_.pop_back(); }

  template <class T>
  void value(const std::string& at, T& v, const schema::Meta& meta) {
    Json j;
    if constexpr (std::is_same_v<T, bool> || std::is_arithmetic_v<T>) {
      j = v;
    } else if constexpr (std::is_same_v<T, std::filesystem::path>) {
      j = v.string();
    } else {
      j = Json::array();
      for (std::size_t k = 0; k < std::size_t(v.size()); ++k) {
        if constexpr (requires { v[k].lower; })
          j.push_back({v[k].lower, v[k].upper});
        else
          j.push_back(v[k]);
      }
    }
    std::string range;
    if constexpr (std::is_same_v<T, bool>)
      range = "true, false";
    else if constexpr (std::is_same_v<T, std::filesystem::path>)
      range = "a file";
    else
      range = meta.range.text();
    row(at, j.dump(), meta.unit, range, meta.doc);
  }
  template <class T>
  void list_value(const std::string& at, T& v, const schema::Meta& meta, std::size_t min_size,
                  std::size_t max_size) {
    Json j = Json::array();
    for (int x : v) j.push_back(x);
    row(at, j.dump(), meta.unit,
        std::to_string(min_size) + " to " + std::to_string(max_size) + " values, each " +
            meta.range.text(),
        meta.doc);
  }
  template <class E, class C>
  void choice_value(const std::string& at, E& v, const C& choices, const char* doc) {
    std::string names, now;
    for (const auto& c : choices) {
      names += std::string(names.empty() ? "" : ", ") + "\"" + c.name + "\"";
      if (c.value == v) now = std::string("\"") + c.name + "\"";
    }
    row(at, now, "", names, doc);
  }

  std::string markdown() const {
    std::ostringstream o;
    for (const Section& s : sections_) {
      if (s.rows.empty()) continue;
      o << "\n### " << (s.path.empty() ? std::string("Top level") : "`" + s.path + "`") << "\n\n"
        << (s.doc.empty() ? "" : capitalised(s.doc) + ".\n\n")
        << "| key | default | unit | range | meaning |\n|---|---|---|---|---|\n";
      for (const std::string& r : s.rows) o << r << "\n";
    }
    return o.str();
  }

 private:
  struct Section {
    std::string path;
    std::string doc;
    std::vector<std::string> rows;
  };
  void row(const std::string& at, const std::string& value, const char* unit,
           const std::string& range, const char* doc) {
    const std::string& prefix = sections_[open_.empty() ? 0 : open_.back()].path;
    const std::string key = prefix.empty() ? at : at.substr(prefix.size() + 1);
    sections_[open_.empty() ? 0 : open_.back()].rows.push_back(
        "| `" + key + "` | `" + value + "` | " + (unit && *unit ? unit : "") + " | " + range +
        " | " + doc + " |");
  }
  static std::string capitalised(std::string text) {
    if (!text.empty() && text[0] >= 'a' && text[0] <= 'z') text[0] = char(text[0] - 'a' + 'A');
    return text;
  }
  std::vector<Section> sections_;
  std::vector<std::size_t> open_;
};
}  // namespace

Stage1Config ExperimentConfig::resolved_stage1() const {
  Stage1Config s = stage1;
  s.seed = seed;
  s.threads = threads;
  return s;
}

Stage2Config ExperimentConfig::resolved_stage2() const {
  Stage2Config s = stage2;
  s.threads = threads;
  return s;
}

namespace {

// A component's field ("TargetSamplerConfig.min_distance") as the config key it comes from
// ("stage1.sampler.min_distance"), for errors found by the stages' and components' own checks.
std::string config_key(const std::string& field, int stage) {
  struct Prefix {
    const char* field;
    const char* key;
  };
  static const Prefix common[] = {
      {"Stage1Config.threads", "threads"}, {"Stage2Config.threads", "threads"},
      {"Stage1Config.seed", "seed"},       {"Stage1Config.", "stage1."},
      {"Stage2Config.", "stage2."},
  };
  static const Prefix stage1[] = {
      {"ReachNetworkConfig.output_max", "stage1.goal_margin"},  // the goal range it bounds
      {"ReachNetworkConfig.", "stage1.network."},
      {"MlpConfig.", "stage1.network.hidden_layers"},
      {"TrialConfig.", "stage1.trial."},
      {"WorldConfig.", "stage1.trial.world."},
      {"PresenterConfig.", "stage1.trial.presenter."},
      {"PadSpec.", "stage1.trial.pads."},
      {"PadSleepConfig.", "stage1.trial.pad_sleep."},
      {"TouchConfig.", "stage1.trial.touch."},
      {"TactileRewardConfig.", "stage1.trial.reward."},
      {"TargetSamplerConfig.", "stage1.sampler."},
      {"TargetSpec.cylinder.", "stage1.target."},
      {"TargetSpec.", "stage1.target."},
      {"MeshSpec.", "stage1.target.mesh."},  // the mesh file's loading
      {"ArmSpec.", "stage1.arm."},
      {"TrainingBufferConfig.", "stage1.buffer."},
      {"AnnealingConfig.", "stage1.noise."},
      {"TrainConfig.", "stage1.train."},
  };
  static const Prefix stage2[] = {
      {"PerturbationNetworkConfig.", "stage2.network."},
      {"PopulationCodeConfig.", "stage2.network."},
      {"MlpConfig.", "stage2.network.hidden_layers"},
      {"GraspTrialConfig.", "stage2.trial."},
      {"PresenterConfig.", "stage2.trial.presenter."},
      {"GraspReflexConfig.", "stage2.trial.reflex."},
      {"GraspTestConfig.", "stage2.trial.test."},
      {"TrainingBufferConfig.", "stage2.buffer."},
      {"AnnealingConfig.", "stage2.perturbation_noise."},
      {"TrainConfig.", "stage2.train."},
  };
  auto match = [&](const auto& table) -> std::optional<std::string> {
    for (const Prefix& p : table) {
      const std::string_view f(p.field);
      if (field.compare(0, f.size(), f) != 0) continue;
      const std::string key = p.key;
      return key.back() == '.' ? key + field.substr(f.size()) : key;
    }
    return std::nullopt;
  };
  if (auto k = match(common)) return *k;
  if (auto k = stage == 1 ? match(stage1) : match(stage2)) return *k;
  return (stage == 1 ? "stage1: " : "stage2: ") + field;
}

// Runs `check`, naming a ConfigError it throws by its config key (and `where`, when given).
template <class F>
void as_config_keys(int stage, const std::string& where, F&& check) {
  try {
    check();
  } catch (const ConfigError& e) {
    const std::string& f = e.field();
    std::string what = e.what();
    if (what.compare(0, f.size() + 2, f + ": ") == 0) what = what.substr(f.size() + 2);
    throw ConfigError(config_key(f, stage), what + where);
  }
}

constexpr int kMaxConfigDepth = 64;

// Bytes of `text` that are not UTF-8 as \xNN, so that a message quoting them is text.
std::string printable(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    std::size_t n = c < 0x80           ? 1
                    : (c >> 5) == 0x6  ? 2
                    : (c >> 4) == 0xE  ? 3
                    : (c >> 3) == 0x1E ? 4
                                       : 0;
    bool ok = n > 0 && i + n <= text.size() && !(c < 0x20 && c != '\n' && c != '\t');
    for (std::size_t k = 1; ok && k < n; ++k)
      ok = (static_cast<unsigned char>(text[i + k]) >> 6) == 0x2;
    if (ok && n > 1 && c < 0xC2) ok = false;  // overlong
    if (ok) {
      out.append(text.substr(i, n));
      i += n;
    } else {
      char b[5];
      std::snprintf(b, sizeof b, "\\x%02X", unsigned(c));
      out += b;
      ++i;
    }
  }
  return out;
}

// Refuses text nested deeper than kMaxConfigDepth arrays and objects (a config file's
// deepest key is 5 levels down), before the parser recurses into it.
void check_depth(std::string_view text, const std::string& source) {
  int depth = 0;
  bool in_string = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (ch == '\\')
        escaped = true;
      else if (ch == '"')
        in_string = false;
    } else if (ch == '"') {
      in_string = true;
    } else if (ch == '[' || ch == '{') {
      if (++depth > kMaxConfigDepth)
        throw ConfigError("config", "nests lists and objects deeper than " +
                                        std::to_string(kMaxConfigDepth) + " levels (at byte " +
                                        std::to_string(i) + "; in " + source + ")");
    } else if (ch == ']' || ch == '}') {
      --depth;
    }
  }
}

// Every check of a config: each declared field against its range (keys named as in the
// file), then the cross-field checks of the stages and their components.
void check_all(const ExperimentConfig& c, const std::string& where) {
  try {
    schema::check(c, "");
  } catch (const ConfigError& e) {
    throw ConfigError(e.field(), std::string(e.what()).substr(e.field().size() + 2) + where);
  }
  const Stage1Config s1 = c.resolved_stage1();
  as_config_keys(1, where, [&] { Stage1::check(s1); });
  as_config_keys(2, where, [&] { Stage2::check(c.resolved_stage2(), s1); });
}

}  // namespace

void validate(const ExperimentConfig& c) {
  check_all(c, "");
}

ExperimentConfig config_from_json(std::string_view text, const std::string& source_given,
                                  const std::filesystem::path& base_dir) {
  const std::string source = printable(source_given);
  if (text.size() > kMaxConfigBytes)
    throw ConfigError("config", "is larger than " + std::to_string(kMaxConfigBytes) +
                                    " bytes, the most a config file may have (in " + source + ")");
  check_depth(text, source);
  Json root;
  try {
    root = Json::parse(text.begin(), text.end());
  } catch (const Json::exception& e) {  // parse_error, or out_of_range for a number like 1e309
    throw ConfigError("config", "is not valid JSON (in " + source + "): " + printable(e.what()));
  }
  if (!root.is_object())
    throw ConfigError("config", "must be a JSON object of keys (in " + source + ")");
  ExperimentConfig c;
  Binder b(Binder::Mode::read, &root, source);
  b.walk(c);
  b.finish();
  std::filesystem::path& mesh = c.stage1.target.mesh.path;
  if (!base_dir.empty() && !mesh.empty() && mesh.is_relative())
    mesh = (base_dir / mesh).lexically_normal();
  check_all(c, " (in " + source + ")");
  return c;
}

ExperimentConfig load_config(const std::filesystem::path& path) {
  const std::string name = printable(path.string());
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ConfigError("config", "cannot read " + name + ": it is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError("config", "cannot read the file " + name);
  // At most one byte past the limit: a larger file (or /dev/zero) is refused unread.
  std::string text(kMaxConfigBytes + 1, '\0');
  in.read(text.data(), std::streamsize(text.size()));
  if (in.bad()) throw ConfigError("config", "reading the file " + name + " failed");
  text.resize(std::size_t(in.gcount()));
  return config_from_json(text, path.string(), std::filesystem::absolute(path).parent_path());
}

std::string to_json(const ExperimentConfig& config) {
  ExperimentConfig c = config;
  Json root = Json::object();
  Binder b(Binder::Mode::write, &root, "");
  b.walk(c);
  return root.dump(2) + "\n";
}

std::string config_reference() {
  ExperimentConfig c;
  Reference r;
  r.walk(c);
  return "# Config reference\n\n"
         "Every key of an experiment config file, generated from the config schema (each "
         "struct's\n`fields()`; docs/architecture.md, \"The config schema\"). A file may give any "
         "subset; a key\nit leaves out keeps the default shown here. Ranges: `[a, b]` closed, "
         "`(a, b)` open,\n`>= a`, `> a`. Regenerate with `graspling config --reference > "
         "docs/config-reference.md`;\nthe test suite fails while this file is out of date.\n" +
         r.markdown();
}

}  // namespace graspling::experiment
