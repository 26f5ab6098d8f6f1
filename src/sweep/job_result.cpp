#include "sweep/job_result.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "physics/drift_json.hpp"
#include "util/angles.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace toptrace::sweep {
namespace {

using Json = nlohmann::ordered_json;

std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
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

// NaN and infinity as null, and back.
double number_or_nan(const Json& j) {
  return j.is_number() ? j.get<double>() : std::nan("");
}

}  // namespace

std::string fingerprint(const scene::Sweep& sweep, const scene::SweepJob& job) {
  return fmt::format("{:016x}", fnv1a(slurp(sweep.scene) + "\n" + job.variant.describe()));
}

void write_result(const std::filesystem::path& file, const JobResult& r) {
  Json parameters = Json::object();
  for (const auto& [key, value] : r.parameters) parameters[key] = Json::parse(value);
  const physics::RunReport& p = r.report;
  Json first = nullptr;
  if (p.first_maximum)
    first = {{"t_s", p.first_maximum->t}, {"theta_deg", p.first_maximum->theta * kDegPerRad}};
  const Json theta = {{"min", p.theta_min * kDegPerRad},
                      {"max", p.theta_max * kDegPerRad},
                      {"axis", r.theta_axis}};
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
  write_file_atomically(file, [&](std::ostream& out) { out << json.dump(2) << "\n"; });
}

std::optional<JobResult> read_result(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) return std::nullopt;
  try {
    const Json j = Json::parse(slurp(file));
    JobResult r;
    r.job = j.at("job").get<std::size_t>();
    r.folder = j.at("folder").get<std::string>();
    r.fingerprint = j.at("fingerprint").get<std::string>();
    for (const auto& [key, value] : j.at("parameters").items())
      r.parameters.emplace_back(key, value.dump());
    r.integrator = j.at("integrator").get<std::string>();
    r.duration = j.at("duration_s").get<double>();
    r.dt = j.at("dt_s").get<double>();
    physics::RunReport& p = r.report;
    p.samples = j.at("samples").get<std::size_t>();
    p.drift = physics::drift_from_json(j.at("drift"));
    const Json& theta = j.at("theta_deg");
    p.theta_min = number_or_nan(theta.at("min")) / kDegPerRad;
    p.theta_max = number_or_nan(theta.at("max")) / kDegPerRad;
    r.theta_axis = theta.value("axis", "R3");  // results written before the key said R3
    if (const Json& f = j.at("first_theta_max"); !f.is_null())
      p.first_maximum = physics::RunReport::Maximum{f.at("t_s").get<double>(),
                                                    f.at("theta_deg").get<double>() / kDegPerRad};
    r.outputs = j.at("outputs").get<std::vector<std::string>>();
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string() + ": not a job result (" + e.what() + ")");
  }
}

void write_failure(const std::filesystem::path& file, std::size_t job, const std::string& error) {
  const Json json = {{"job", job}, {"error", error}};
  write_file_atomically(file, [&](std::ostream& out) { out << json.dump(2) << "\n"; });
}

std::optional<std::string> read_failure(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) return std::nullopt;
  try {
    return Json::parse(slurp(file)).at("error").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    return "unreadable " + file.filename().string() + " (" + e.what() + ")";
  }
}

}  // namespace toptrace::sweep
