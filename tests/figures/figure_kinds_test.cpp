// The figure kinds' two tables (scene/figure_kinds.hpp, figures/figure_kinds.hpp) and what
// [figure] refuses by kind: keys of another kind, observables' names, the set's own file names,
// variants a kind cannot draw; and figures.toml's keys.
#include "figures/figure_kinds.hpp"

#include <gtest/gtest.h>

#include <string>

#include "figures/figure_input.hpp"
#include "scene/figure_set_file.hpp"
#include "temp_dir.hpp"
#include "util/error.hpp"

namespace toptrace::figures {
namespace {

constexpr const char* kKindHead = "# Fig. \"K\": \"A kind.\"\n# Shows: it.\n";
constexpr const char* kKindTop =
    "[body]\ncone = { mass = 0.1, height = 0.12, radius = 0.06 }\n"
    "[initial]\nmotion = \"euler\"\ntheta = \"30 deg\"\ntheta_dot = 0\nphi_dot = 0\n"
    "psi_dot = \"10 rev/s\"\n[simulation]\nduration = 0.5\n";

std::string kind_refusal(const std::string& figure) {
  const toptrace::testing::TempDir dir("figure-kinds");
  try {
    read_figure_input(dir.write("k.toml", std::string(kKindHead) + kKindTop + figure), "k.toml");
  } catch (const InputError& e) {
    const std::string what = e.what();
    return what.substr(what.find("k.toml"));
  }
  return "accepted";
}

// Every kind a scene can name parses to itself and has its drawer, in the enum's order.
TEST(FigureKinds, EveryKindNamedInSceneHasItsDrawer) {
  ASSERT_EQ(scene::figure_kind_specs().size(), scene::kFigureKindCount);
  for (const scene::FigureKindSpec& spec : scene::figure_kind_specs()) {
    EXPECT_EQ(figure_kind_drawer(spec.kind).kind, spec.kind) << spec.name;
    EXPECT_NE(figure_kind_drawer(spec.kind).make, nullptr) << spec.name << ": no way to draw it";
    EXPECT_NE(figure_kind_drawer(spec.kind).files, nullptr) << spec.name << ": no files planned";
    EXPECT_EQ(scene::figure_kind_name(spec.kind), spec.name);
  }
  EXPECT_EQ(scene::figure_kind_name(scene::FigureKind::Series), "series");
  EXPECT_EQ(scene::figure_kind_name(scene::FigureKind::Phase), "phase");
}

TEST(FigureKinds, RefusalsNameTheFileLineAndKey) {
  EXPECT_EQ(kind_refusal("[figure]\nname = \"f\"\nkind = \"trace-panels\"\ny = [\"theta\"]\n"),
            "k.toml:16:5: figure.y: kind = \"trace-panels\" takes no key \"y\" (it is a key of "
            "kind \"series\", \"phase\"); expected one of: \"name\", \"kind\", \"at\", "
            "\"columns\", \"titles\", \"vary\"");
  EXPECT_EQ(
      kind_refusal("[figure]\nname = \"f\"\nkind = \"series\"\ny = [\"theta\", \"thetadot\"]\n"),
      "k.toml:16:15: figure.y[1]: found \"thetadot\", expected one of: t, theta, phi, psi, "
      "theta_dot, phi_dot, psi_dot, energy, energy_error, k_dot_m, R11, R12, R13, R21, "
      "R22, R23, R31, R32, R33, Omega1, Omega2, Omega3 (did you mean \"theta_dot\"?)");
  // A misspelling of phi_dot is offered phi_dot alone, not psi_dot (a name of another meaning).
  EXPECT_NE(
      kind_refusal("[figure]\nname = \"f\"\nkind = \"phase\"\nx = \"theta\"\ny = \"phi_dott\"\n")
          .find("(did you mean \"phi_dot\"?)"),
      std::string::npos);
  EXPECT_EQ(kind_refusal("[figure]\nname = \"f\"\nkind = \"phase\"\nx = \"theta\"\n"),
            "k.toml:13:1: figure.y: missing required key 'y', expected an observable's name, e.g. "
            "\"theta_dot\"");
  EXPECT_EQ(kind_refusal("[figure]\nname = \"index\"\nkind = \"series\"\ny = [\"theta\"]\n"),
            "k.toml:14:8: figure.name: found \"index\", the name of the figure set's own "
            "index.html (the set writes table1.md, table1.csv, table1.json, figures.json, "
            "index.html), expected another name");
  EXPECT_EQ(kind_refusal("[figure]\nname = \"f\"\nkind = \"series\"\ny = [\"theta\"]\nlabels = "
                         "[\"a\", \"b\"]\n"),
            "k.toml:17:10: figure.labels: found an array of 2 elements, expected 1 strings, one "
            "label per curve (variant)");
  EXPECT_EQ(kind_refusal("[figure]\nname = \"f\"\nkind = \"potential\"\n"),
            "k.toml: figure \"f\" (kind = \"potential\") needs motion = \"awakened\" in every "
            "variant; variant 0 is \"euler\"");
  EXPECT_EQ(kind_refusal("[figure]\nname = \"f\"\nkind = \"series\"\ny = [\"theta\"]\n"),
            "accepted");
}

TEST(FigureSetFile, KeysAreReadAndUnknownOnesRefusedWithTheirLine) {
  const scene::FigureSetFile f = scene::parse_figure_set_file(
      "title = \"T\"\nsource = \"S\"\nintro = \"I\"\ntable1 = true\norder = [\"b\", \"a\"]\n",
      "figures.toml");
  EXPECT_EQ(f.title, "T");
  EXPECT_EQ(f.source, "S");
  EXPECT_EQ(f.intro, "I");
  EXPECT_TRUE(f.table1);
  ASSERT_EQ(f.order.size(), 2u);
  EXPECT_EQ(f.order[1].name, "a");
  EXPECT_EQ(f.order[1].where, "figures.toml:5:15: order[1]");
  EXPECT_FALSE(scene::parse_figure_set_file("", "figures.toml").table1);
  try {
    scene::parse_figure_set_file("title = \"T\"\ntitel = \"U\"\n", "figures.toml");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("figures.toml:2:1: titel: unknown key 'titel' (did you "
                                         "mean 'title'?)"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace toptrace::figures
