#include "checkpoint.hpp"

#include "graspling/common/binary_io.hpp"
#include "graspling/common/errors.hpp"

namespace graspling::experiment::detail {

using Json = Record::Json;

std::string to_bytes(const Checkpoint& c) {
  io::ByteWriter w;
  w.bytes("GRSPEXP1");
  w.u32(kCheckpointVersion);
  auto blob = [&](const std::string& b) {
    w.u64(b.size());
    w.bytes(b);
  };
  blob(c.config_json);
  blob(c.backend);
  w.u32(c.record.phase);
  blob(c.record.curve.dump());
  blob(c.record.stage1_eval.dump());
  blob(c.record.stage2_eval.dump());
  blob(c.record.stage2_eval_u.dump());
  blob(c.record.stage2_ceiling.dump());
  blob(c.record.csv);
  blob(c.record.stage2_outcomes);
  w.u64(c.record.sim_steps);
  w.f64(c.record.stage1_wall);
  w.f64(c.record.stage2_wall);
  w.f64(c.record.total_wall);
  blob(c.stage1_state);
  blob(c.stage2_state);
  return w.finish();
}

Checkpoint checkpoint_from_bytes(std::string_view bytes, const std::string& source) {
  io::ByteReader r(bytes, source);
  const std::uint32_t version = r.begin("GRSPEXP1", "experiment checkpoint");
  if (version != kCheckpointVersion)
    r.fail("checkpoint format " + std::to_string(version) + ", this build reads format " +
           std::to_string(kCheckpointVersion) + "; start the run afresh (--force)");
  auto blob = [&](std::string_view what) { return std::string(r.bytes(r.u64(what), what)); };
  Checkpoint c;
  c.config_json = blob("config");
  c.backend = blob("backend");
  c.record.phase = r.u32("phase");
  if (c.record.phase > done) r.fail("unknown phase " + std::to_string(c.record.phase));
  try {
    c.record.curve = Json::parse(blob("learning curve"));
    c.record.stage1_eval = Json::parse(blob("stage 1 evaluation"));
    c.record.stage2_eval = Json::parse(blob("stage 2 evaluation"));
    c.record.stage2_eval_u = Json::parse(blob("stage 2 evaluation without perturbation"));
    c.record.stage2_ceiling = Json::parse(blob("stage 2 grasp ceiling"));
  } catch (const Json::exception& e) {
    r.fail(std::string("a stored evaluation does not parse: ") + e.what());
  }
  c.record.csv = blob("trial rows");
  c.record.stage2_outcomes = blob("stage 2 outcomes");
  c.record.sim_steps = r.u64("sim steps");
  c.record.stage1_wall = r.f64("stage 1 wall time");
  c.record.stage2_wall = r.f64("stage 2 wall time");
  c.record.total_wall = r.f64("wall time");
  c.stage1_state = blob("stage 1 state");
  c.stage2_state = blob("stage 2 state");
  r.end();
  return c;
}

void check_record(const Record& rec, std::size_t grid_points, const std::string& source) {
  auto fail = [&](const std::string& what) {
    throw FormatError(source, "the run's record " + what);
  };
  if (!rec.curve.is_array()) fail("holds a learning curve that is not a list");
  for (const Json& point : rec.curve)
    if (!point.is_object()) fail("holds a learning-curve point that is not an object");
  // Each result is written when its phase ends, and only then.
  auto result = [&](const Json& j, const char* what, bool done) {
    if (done && !j.is_object()) fail(std::string("lacks the ") + what + " of a phase done");
    if (!done && !j.is_null()) fail(std::string("holds a ") + what + " of a phase not done");
  };
  result(rec.stage1_eval, "Stage 1 evaluation", rec.phase > stage1_eval);
  result(rec.stage2_eval, "Stage 2 evaluation", rec.phase > stage2_eval);
  result(rec.stage2_eval_u, "Stage 2 evaluation without perturbation",
         rec.phase > stage2_eval_unperturbed);
  if (rec.phase == done ? !(rec.stage2_ceiling.is_null() || rec.stage2_ceiling.is_object())
                        : !rec.stage2_ceiling.is_null())
    fail("holds a grasp ceiling that is not an object, or one of a phase not done");
  for (const Json* e : {&rec.stage2_eval, &rec.stage2_eval_u}) {
    if (e->is_null()) continue;
    const auto points = e->find("points");
    if (points == e->end() || !points->is_array() || points->size() != grid_points)
      fail("holds a Stage 2 evaluation without its " + std::to_string(grid_points) +
           " grid points");
    for (const Json& p : *points)
      if (!p.is_object() || !p.contains("grasped") || !p["grasped"].is_boolean())
        fail("holds a Stage 2 evaluation point without its outcome");
  }
}

}  // namespace graspling::experiment::detail
