#include <catch2/catch.hpp>

#include <array>
#include <string>
#include <vector>

#include "graspling/common/schema.hpp"

// A small config tree declared as the library's are: a nested section with an inherited unit,
// a flattened struct, named sections, a list and a choice.
namespace demo {

using namespace graspling;

enum class Shape { round, square };
inline constexpr schema::Choice<Shape> kShapes[] = {{"round", Shape::round},
                                                    {"square", Shape::square}};

struct Pair {
  double lower = 0, upper = 1;
};

struct Schedule {
  double initial = 1.0;
  int steps = 10;
};
template <class V>
void fields(V& v, schema::Tag<Schedule>) {
  v.field("initial", &Schedule::initial, {nullptr, schema::at_least(0), "start value"});
  v.field("steps", &Schedule::steps, {"steps", schema::between(1, 100), "how many"});
}

struct Size {
  double radius = 0.1;
};
template <class V>
void fields(V& v, schema::Tag<Size>) {
  v.field("radius", &Size::radius, {"m", schema::above(0), "radius"});
}

struct Part {
  std::string name;
  double mass = 1.0;
};
template <class V>
void fields(V& v, schema::Tag<Part>) {
  v.field("mass", &Part::mass, {"kg", schema::above(0), "mass"});
}

struct Config {
  double timeout = 3.0;
  bool on = true;
  std::array<double, 3> gains{{1, 2, 3}};
  std::array<Pair, 2> ranges{};
  std::vector<int> layers{16};
  Shape shape = Shape::round;
  Schedule noise;
  Size size;
  std::vector<Part> parts{{"thumb", 1.0}, {"index", 2.0}};
};
template <class V>
void fields(V& v, schema::Tag<Config>) {
  v.field("timeout", &Config::timeout, {"s", schema::above(0), "longest"});
  v.field("on", &Config::on, {"", {}, "a flag"});
  v.field("gains", &Config::gains, {"", schema::at_least(0), "per axis"});
  v.field("ranges", &Config::ranges, {"rad", schema::between(-3, 3), "pairs"});
  v.list("layers", &Config::layers, {"units", schema::between(1, 64), "sizes"}, 1, 3);
  v.choice("shape", &Config::shape, kShapes, "the shape");
  v.section("noise", &Config::noise, "the noise", "rad");
  v.flatten("size", &Config::size);
  v.named_sections("parts", &Config::parts, &Part::name, "each part");
}

}  // namespace demo

namespace {

std::string refusal(const demo::Config& c) {
  try {
    graspling::schema::check(c, "Config");
  } catch (const graspling::ConfigError& e) {
    return e.what();
  }
  return "";
}

// Records what a walk visits: each value's path and resolved unit.
struct Recorder : graspling::schema::Walker<Recorder> {
  std::vector<std::string> seen;
  template <class T>
  void value(const std::string& at, T&, const graspling::schema::Meta& m) {
    seen.push_back(at + " " + m.unit);
  }
  template <class T>
  void list_value(const std::string& at, T&, const graspling::schema::Meta& m, std::size_t,
                  std::size_t) {
    seen.push_back(at + " " + m.unit);
  }
  template <class E, class C>
  void choice_value(const std::string& at, E&, const C&, const char*) {
    seen.push_back(at);
  }
  bool enter(const std::string& at, const char*) {
    seen.push_back("enter " + at);
    return true;
  }
  void leave(const std::string& at) { seen.push_back("leave " + at); }
};

}  // namespace

TEST_CASE("a range says what it allows and refuses what it does not", "[common][schema]") {
  using namespace graspling::schema;
  CHECK(above(0).text() == "> 0");
  CHECK(at_least(1).text() == ">= 1");
  CHECK(between(0, 1).text() == "[0, 1]");
  CHECK(Range{0, 0.05, true, false}.text() == "(0, 0.05]");
  CHECK(any().text() == "any");
  CHECK(above(0).describe("s") == "must be > 0 s");
  CHECK(between(0, 1).describe("") == "must be in [0, 1]");
  CHECK(any().describe("m") == "must be a finite number");
  CHECK_FALSE(above(0).contains(0));
  CHECK(at_least(0).contains(0));
  CHECK_FALSE(any().contains(std::numeric_limits<double>::quiet_NaN()));
  CHECK_FALSE(any().contains(std::numeric_limits<double>::infinity()));
}

TEST_CASE("the checker names the bad field by its path", "[common][schema]") {
  demo::Config c;
  CHECK(refusal(c).empty());
  c.timeout = 0;
  CHECK(refusal(c) == "Config.timeout: must be > 0 s, got 0");
  c = {};
  c.gains[2] = -1;
  CHECK_THAT(refusal(c), Catch::StartsWith("Config.gains[2]: must be >= 0"));
  c = {};
  c.ranges[1] = {2, 1};
  CHECK_THAT(refusal(c), Catch::StartsWith("Config.ranges[1]: lower must be <= upper"));
  c = {};
  c.ranges[0] = {-4, 1};
  CHECK_THAT(refusal(c), Catch::StartsWith("Config.ranges[0]: must be in [-3, 3] rad"));
  c = {};
  c.layers = {};
  CHECK_THAT(refusal(c), Catch::StartsWith("Config.layers: must have 1 to 3 values"));
  c.layers = {8, 0};
  CHECK_THAT(refusal(c), Catch::StartsWith("Config.layers[1]: must be in [1, 64] units"));
  c = {};
  c.shape = static_cast<demo::Shape>(7);
  CHECK_THAT(refusal(c), Catch::StartsWith("Config.shape: must be one of round, square"));
  c = {};
  c.noise.initial = -1;  // the section's unit
  CHECK(refusal(c) == "Config.noise.initial: must be >= 0 rad, got -1");
  c = {};
  c.size.radius = 0;  // a flattened struct is named by its member
  CHECK_THAT(refusal(c), Catch::StartsWith("Config.size.radius:"));
  c = {};
  c.parts[1].mass = 0;  // named sections by their names
  CHECK_THAT(refusal(c), Catch::StartsWith("Config.parts.index.mass:"));
}

TEST_CASE("a walk visits every declared field in order, with units resolved", "[common][schema]") {
  demo::Config c;
  Recorder r;
  r.walk(c);
  const std::vector<std::string> want = {"timeout s",
                                         "on ",
                                         "gains ",
                                         "ranges rad",
                                         "layers units",
                                         "shape",
                                         "enter noise",
                                         "noise.initial rad",
                                         "noise.steps steps",
                                         "leave noise",
                                         "radius m",
                                         "enter parts",
                                         "enter parts.thumb",
                                         "parts.thumb.mass kg",
                                         "leave parts.thumb",
                                         "enter parts.index",
                                         "parts.index.mass kg",
                                         "leave parts.index",
                                         "leave parts"};
  CHECK(r.seen == want);
}
