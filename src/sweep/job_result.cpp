#include "sweep/job_result.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "options/names.hpp"
#include "physics/drift_json.hpp"
#include "util/angles.hpp"
#include "util/atomic_file.hpp"
#include "util/confined_dir.hpp"
#include "util/error.hpp"
#include "util/input_file.hpp"
#include "util/json_input.hpp"
#include "util/relative_path.hpp"

namespace toptrace::sweep {
namespace {

using Json = nlohmann::ordered_json;

std::string slurp(const std::filesystem::path& file) {  // the scene, for the fingerprint
  return read_input_file(file, kMaxTextInputBytes, "scene file");
}

// FNV-1a, 64 bits: stable across builds and machines (std::hash is not).
std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace

std::string fingerprint(const scene::Sweep& sweep, const scene::SweepJob& job) {
  return fmt::format("{:016x}", fnv1a(slurp(sweep.scene) + "\n" + job.variant.describe()));
}

namespace {

// A result is a few kB; a job's error a few lines. Anything far larger is not one.
constexpr std::size_t kMaxResultBytes = std::size_t{4} << 20;
constexpr std::size_t kMaxFailureBytes = std::size_t{1} << 20;
constexpr std::size_t kMaxParameters = 1000;
constexpr std::size_t kMaxOutputs = 1000;
constexpr std::size_t kMaxTextBytes = 4096;

std::filesystem::path file_of(const std::filesystem::path& dir, const scene::SweepJob& job,
                              const char* name) {
  return dir / job.folder / name;
}

// The file's bytes inside `dir` (a link inside it refused), or nothing when it is not there.
std::optional<std::string> read_inside(const std::filesystem::path& dir, const scene::SweepJob& job,
                                       const char* name, std::size_t max_bytes) {
  const std::filesystem::path relative = std::filesystem::path(job.folder) / name;
  std::error_code ec;
  const auto folder = std::filesystem::symlink_status(dir / job.folder, ec);
  if (std::filesystem::is_symlink(folder))  // never read (or written) through
    throw InputError((dir / relative).string() + ": refusing to read through the symbolic link " +
                     (dir / job.folder).string() + " (-> " +
                     std::filesystem::read_symlink(dir / job.folder, ec).string() +
                     ") inside the sweep's folder " + dir.string());
  if (!std::filesystem::exists(folder) ||
      !std::filesystem::exists(std::filesystem::symlink_status(dir / relative, ec)))
    return std::nullopt;
  return read_confined_file(dir, relative, dir / relative, max_bytes);
}

double maybe_number(const JsonInput& in, const Json& parent, const char* key,
                    const std::string& where) {
  return in.number_or_null(parent, key, where);
}

}  // namespace

void write_result(const std::filesystem::path& dir, const JobResult& r) {
  Json parameters = Json::object();
  for (const auto& [key, value] : r.parameters) parameters[key] = Json::parse(value);
  const physics::RunReport& p = r.report;
  Json first = nullptr;
  if (p.first_maximum)
    first = {{"t_s", p.first_maximum->t}, {"theta_deg", p.first_maximum->theta * kDegPerRad}};
  const Json theta = {
      {"min", p.theta_min * kDegPerRad}, {"max", p.theta_max * kDegPerRad}, {"axis", r.theta_axis}};
  const Json json = {{"job", r.job},
                     {"folder", r.folder},
                     {"fingerprint", r.fingerprint},
                     {"parameters", parameters},
                     {"integrator", r.integrator},
                     {"duration_s", r.duration},
                     {"dt_s", r.dt},
                     {"samples", p.samples},
                     {"drift", physics::drift_json(p.drift)},
                     {"theta_deg", theta},
                     {"first_theta_max", first},
                     {"outputs", r.outputs}};
  write_file_atomically(dir / r.folder / kResultFile, dir,
                        [&](std::ostream& out) { out << json.dump(2) << "\n"; });
}

JobResult parse_result(std::string_view text, const std::string& name) {
  const JsonInput in(text, name);
  const Json& j = in.root();
  JobResult r;
  r.job = static_cast<std::size_t>(in.integer(j, "job", "", 0, scene::kMaxSweepJobs));
  r.folder = in.text(j, "folder", "", kMaxTextBytes);
  r.fingerprint = in.hex(j, "fingerprint", "", 16);
  const Json& parameters = in.object(j, "parameters", "");
  if (parameters.size() > kMaxParameters) in.fail("parameters", "too many parameters");
  for (const auto& [key, value] : parameters.items()) {
    if (key.size() > kMaxTextBytes) in.fail("parameters", "a key too long");
    // Each a value as the sweep file wrote it ("10 rev/s", 26, [0, 0, 1]), kept as JSON text.
    const std::string where = JsonInput::at("parameters", key);
    if (value.is_object() || value.is_null())
      in.fail(where, "found " + std::string(value.type_name()) +
                         ", expected a value (a string, number, boolean or array)");
    std::string json = value.dump();
    if (json.size() > kMaxTextBytes)
      in.fail(where, fmt::format("longer than {} bytes", kMaxTextBytes));
    r.parameters.emplace_back(key, std::move(json));
  }
  r.integrator = in.text(j, "integrator", "", kMaxTextBytes);
  r.duration = in.number(j, "duration_s", "");
  r.dt = in.number(j, "dt_s", "");
  if (!(r.duration >= 0) || !(r.dt >= 0)) in.fail("", "duration_s and dt_s must be >= 0");
  physics::RunReport& p = r.report;
  p.samples = static_cast<std::size_t>(in.integer(j, "samples", "", 0, INT64_MAX));
  const Json& d = in.object(j, "drift", "");
  p.drift = {
      maybe_number(in, d, "energy_rel", "drift"), maybe_number(in, d, "k_dot_m_abs", "drift"),
      maybe_number(in, d, "K_norm_abs", "drift"), maybe_number(in, d, "orthogonality", "drift"),
      maybe_number(in, d, "omega3_abs", "drift")};
  // Absent in results written before the key: then Ω3 was taken for an invariant (a top's).
  if (const Json* invariant = in.optional_member(d, "omega3_invariant", "drift")) {
    if (!invariant->is_boolean())
      in.fail(JsonInput::at("drift", "omega3_invariant"),
              "found " + std::string(invariant->type_name()) + ", expected true or false");
    p.drift.omega3_invariant = invariant->get<bool>();
  }
  const Json& theta = in.object(j, "theta_deg", "");
  p.theta_min = maybe_number(in, theta, "min", "theta_deg") / kDegPerRad;
  p.theta_max = maybe_number(in, theta, "max", "theta_deg") / kDegPerRad;
  // The axis the θ columns are of; results written before the key were of R3.
  r.theta_axis = in.optional_member(theta, "axis", "theta_deg")
                     ? in.text(theta, "axis", "theta_deg", kMaxTextBytes)
                     : std::string("R3");
  if (std::find(options::kTraceAxisNames.begin(), options::kTraceAxisNames.end(), r.theta_axis) ==
      options::kTraceAxisNames.end())
    in.fail(JsonInput::at("theta_deg", "axis"), "found \"" + r.theta_axis + "\", expected one of " +
                                                    options::quoted_list(options::kTraceAxisNames));
  if (const Json& f = in.member(j, "first_theta_max", ""); !f.is_null())
    p.first_maximum =
        physics::RunReport::Maximum{in.number(f, "t_s", "first_theta_max"),
                                    in.number(f, "theta_deg", "first_theta_max") / kDegPerRad};
  const Json& outputs = in.array(j, "outputs", "", kMaxOutputs);
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const std::string where = JsonInput::at("outputs", i);
    const std::string out = in.string_value(outputs[i], where, kMaxTextBytes);
    if (const auto problem = relative_path_problem(out))
      in.fail(where, "found \"" + out + "\", " + *problem);
    r.outputs.push_back(out);
  }
  return r;
}

std::optional<JobResult> read_result(const std::filesystem::path& dir, const scene::SweepJob& job) {
  const std::optional<std::string> text = read_inside(dir, job, kResultFile, kMaxResultBytes);
  if (!text) return std::nullopt;
  const std::string name = file_of(dir, job, kResultFile).string();
  JobResult r = parse_result(*text, name);
  // The folder is the sweep's to name, never the file's: a result that names another is not
  // this job's (and nothing it names is read or written).
  if (r.job != job.index || r.folder != job.folder)
    throw InputError(fmt::format("{}: job: found job {} in folder \"{}\", expected job {} in {}",
                                 name, r.job, r.folder, job.index, job.folder));
  return r;
}

void write_failure(const std::filesystem::path& dir, const scene::SweepJob& job,
                   const std::string& error) {
  const Json json = {{"job", job.index}, {"error", error}};
  write_file_atomically(file_of(dir, job, kFailureFile), dir,
                        [&](std::ostream& out) { out << json.dump(2) << "\n"; });
}

namespace {

// The failure record's error, validated as this job's.
std::string parse_failure(const std::string& text, const std::string& name,
                          const scene::SweepJob& job) {
  const JsonInput in(text, name);
  const std::int64_t index = in.integer(in.root(), "job", "", 0, scene::kMaxSweepJobs);
  if (static_cast<std::size_t>(index) != job.index)
    in.fail("job", fmt::format("found {}, expected {}", index, job.index));
  return in.text(in.root(), "error", "", kMaxFailureBytes);
}

}  // namespace

std::optional<std::string> read_failure(const std::filesystem::path& dir,
                                        const scene::SweepJob& job) {
  const std::string name = file_of(dir, job, kFailureFile).string();
  try {
    const std::optional<std::string> text = read_inside(dir, job, kFailureFile, kMaxFailureBytes);
    if (!text) return std::nullopt;
    return parse_failure(*text, name, job);
  } catch (const InputError& e) {
    return std::string("unreadable failure record: ") + e.what();
  }
}

void remove_failure(const std::filesystem::path& dir, const scene::SweepJob& job) {
  const std::filesystem::path relative = std::filesystem::path(job.folder) / kFailureFile;
  try {
    const std::optional<std::string> text = read_inside(dir, job, kFailureFile, kMaxFailureBytes);
    if (!text) return;
    parse_failure(*text, (dir / relative).string(), job);  // this job's own record, else kept
    remove_confined_file(dir, relative);
  } catch (const InputError&) {
    // Not a record this job left: not ours to remove.
  }
}

}  // namespace toptrace::sweep
