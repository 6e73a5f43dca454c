#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <functional>

#include "graspling/common/errors.hpp"
#include "graspling/learn/training_buffer.hpp"
#include "temp_dir.hpp"

using namespace graspling;
using namespace graspling::learn;
using graspling::ConfigError;

namespace {

TrainingItem item(double k) {
  return {Eigen::VectorXd::Constant(3, k), Eigen::VectorXd::Constant(3, -k), 0.5 + k};
}

std::string field_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.field();
  }
  return "<no ConfigError>";
}

}  // namespace

TEST_CASE("the buffer keeps the most recent items, oldest first", "[learn][buffer]") {
  TrainingBufferConfig c;
  c.capacity = 3;
  auto b = TrainingBuffer::create(c);
  REQUIRE(b.empty());
  for (int k = 0; k < 5; ++k) b.log(item(k));
  REQUIRE(b.size() == 3);
  REQUIRE(b.total_logged() == 5);
  CHECK(b[0].input[0] == 2.0);
  CHECK(b[1].input[0] == 3.0);
  CHECK(b[2].input[0] == 4.0);
  CHECK(b[2].target[0] == -4.0);
  CHECK(b[2].reward == 4.5);
  b.clear();
  REQUIRE(b.empty());
  b.log(item(9));
  CHECK(b[0].input[0] == 9.0);
  CHECK(b.total_logged() == 6);
}

TEST_CASE("the default buffer holds the paper's 175 items", "[learn][buffer]") {
  auto b = TrainingBuffer::create({});
  REQUIRE(b.capacity() == 175);
  for (int k = 0; k < 200; ++k) b.log(item(k));
  REQUIRE(b.size() == 175);
  CHECK(b[0].input[0] == 25.0);
  CHECK(b[174].input[0] == 199.0);
}

TEST_CASE("buffer save and load are exact", "[learn][buffer][checkpoint]") {
  test::TempDir dir;
  TrainingBufferConfig c;
  c.capacity = 4;
  auto b = TrainingBuffer::create(c);
  for (int k = 0; k < 6; ++k)
    b.log(Eigen::VectorXd::Constant(3, std::sqrt(k + 0.1)), Eigen::VectorXd::Constant(3, 1.0 / 3),
          k / 7.0);
  b.save(dir / "buffer.bin");
  REQUIRE(test::count_entries(dir.path()) == 1);
  auto loaded = TrainingBuffer::create(c);
  loaded.load(dir / "buffer.bin");
  REQUIRE(loaded.size() == b.size());
  REQUIRE(loaded.total_logged() == b.total_logged());
  for (std::size_t i = 0; i < b.size(); ++i) {
    CHECK(loaded[i].input == b[i].input);
    CHECK(loaded[i].target == b[i].target);
    CHECK(loaded[i].reward == b[i].reward);
  }
  // Logging continues the same way after a load.
  b.log(item(20));
  loaded.log(item(20));
  REQUIRE(loaded.to_bytes() == b.to_bytes());
}

TEST_CASE("a damaged or mismatched buffer file is refused", "[learn][buffer][checkpoint]") {
  test::TempDir dir;
  auto b = TrainingBuffer::create({});
  for (int k = 0; k < 10; ++k) b.log(item(k));
  const std::string bytes = b.to_bytes();
  auto target = TrainingBuffer::create({});
  target.log(item(42));
  const auto path = dir / "buf.bin";

  std::ofstream(path, std::ios::binary) << bytes.substr(0, bytes.size() - 30);
  REQUIRE_THROWS_WITH(target.load(path),
                      Catch::Contains(path.string()) && Catch::Contains("truncated"));

  TrainingBufferConfig small;
  small.capacity = 10;
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  auto other = TrainingBuffer::create(small);
  REQUIRE_THROWS_WITH(other.load(path),
                      Catch::Contains("shape mismatch") && Catch::Contains("capacity 175"));
  REQUIRE_THROWS_AS(other.load(path), FormatError);
  // Refused files change nothing.
  REQUIRE(target.size() == 1);
  REQUIRE(target[0].input[0] == 42.0);
}

TEST_CASE("bad buffer configs and items are refused naming the field", "[learn][buffer][config]") {
  TrainingBufferConfig c;
  c.capacity = 0;
  CHECK(field_of([&] { TrainingBuffer::create(c); }) == "TrainingBufferConfig.capacity");
  c = {};
  c.input_size = 0;
  CHECK(field_of([&] { TrainingBuffer::create(c); }) == "TrainingBufferConfig.input_size");
  c = {};
  c.target_size = -1;
  CHECK(field_of([&] { TrainingBuffer::create(c); }) == "TrainingBufferConfig.target_size");

  auto b = TrainingBuffer::create({});
  const Eigen::VectorXd v3 = Eigen::VectorXd::Zero(3);
  CHECK(field_of([&] { b.log(v3, v3, -1.0); }) == "TrainingItem.reward");
  CHECK(field_of([&] { b.log(v3, v3, std::nan("")); }) == "TrainingItem.reward");
  CHECK(field_of([&] { b.log(Eigen::VectorXd::Zero(2), v3, 1.0); }) == "TrainingItem.input");
  CHECK(field_of([&] { b.log(v3, Eigen::VectorXd::Zero(4), 1.0); }) == "TrainingItem.target");
  CHECK(field_of([&] { b.log(v3, Eigen::VectorXd::Constant(3, INFINITY), 1.0); }) ==
        "TrainingItem.target");
  REQUIRE(b.empty());
}
