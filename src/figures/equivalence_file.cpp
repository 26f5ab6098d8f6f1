#include "figures/equivalence_file.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "physics/euler_equivalence.hpp"
#include "util/atomic_file.hpp"

namespace toptrace::figures {
namespace {

// What the three numbers mean, said from the numbers (a difference at the integrations' error
// means the same motion; one of order the motion itself means another motion).
std::string meaning(const physics::EquivalenceReport& r) {
  constexpr double kSame = 1e-6;  // far above 1e-13 tolerances, far below any real difference
  const bool paper_same = r.paper_vs_frame_free < kSame;
  const bool textbook_same = r.textbook_k_frame_vs_frame_free < kSame;
  std::string text = fmt::format(
      "Over {:.3f} s ({} samples), R3 from the paper's Euler-angle equations (ss6.1–ss6.3) "
      "differs from R3 of the frame-free (hb8, hb9) by at most {:.1e}; R3 from the textbook "
      "equations of (ss7.1), written in a lab frame whose e3 is k, by at most {:.1e}. ",
      r.t1 - r.t0, r.samples, r.paper_vs_frame_free, r.textbook_k_frame_vs_frame_free);
  if (paper_same && textbook_same)
    text +=
        "Both are the integrations' own error: the three describe one and the same motion. The "
        "textbook Lagrangian describes this top correctly once it is written in a lab frame whose "
        "e3 is k; there R(0) ≠ 1, so the motion starts from Euler angles that are not zero. The "
        "k2 term of (ss7) comes from the paper's choice of its lab frame by R(0) = 1, not from a "
        "term the textbooks miss.";
  else
    text += "A difference this large means the forms describe different motions here.";
  text += fmt::format(
      " Using the textbook potential b cos θ in the paper's frame (k ≠ e3), as if (ss7.1) held "
      "there, gives R3 off by up to {:.2f}: that is the slip the paper warns against.",
      r.textbook_paper_frame_vs_frame_free);
  return text;
}

}  // namespace

FigureRecord make_equivalence(const FigureInput& in, const std::filesystem::path& dir) {
  const scene::Scene& s = in.variants.front();
  const physics::Model model = physics::make_model(s.body, s.gravity);
  const physics::EquivalenceReport r = physics::compare_euler_forms(model, s.initial);
  FigureRecord record;
  record.name = in.def().name;
  const std::string file = record.name + ".json";
  const nlohmann::ordered_json json = {
      {"scene", in.relative_path},
      {"motion", s.title},
      {"k", {s.gravity.k.x(), s.gravity.k.y(), s.gravity.k.z()}},
      {"window_s", {r.t0, r.t1}},
      {"samples", r.samples},
      {"max_R3_difference_in_k_frame",
       {{"paper_ss6_vs_frame_free_hb8_hb9", r.paper_vs_frame_free},
        {"textbook_ss7_1_in_k_frame_vs_frame_free", r.textbook_k_frame_vs_frame_free},
        {"textbook_potential_in_paper_frame_vs_frame_free", r.textbook_paper_frame_vs_frame_free}}},
      {"meaning", meaning(r)}};
  write_file_atomically(dir / file, dir, [&](std::ostream& out) { out << json.dump(2) << "\n"; });
  record.files = {file};
  record.marks = {{"", "paper_vs_frame_free", r.paper_vs_frame_free},
                  {"", "textbook_k_frame_vs_frame_free", r.textbook_k_frame_vs_frame_free},
                  {"", "textbook_paper_frame_vs_frame_free", r.textbook_paper_frame_vs_frame_free}};
  record.notes = {meaning(r)};
  return record;
}

}  // namespace toptrace::figures
