// One validation path for the texts a figure draws: what the plot would refuse while drawing
// (markup it cannot parse, a text longer than it draws) is refused by the scene's check first,
// at the entry's file:line:column; what the check accepts, the plot draws. The check and the plot
// use the one markup parser (util/markup.hpp), and this test holds them to it: for each text,
// "check accepts" and "plot::validate_figure accepts" agree.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "figures/figure_input.hpp"
#include "figures/observable_figure.hpp"
#include "figures/plots_2d.hpp"
#include "plot/validate.hpp"
#include "temp_dir.hpp"
#include "util/error.hpp"

namespace toptrace::figures {
namespace {

constexpr const char* kTextsHead = "# Fig. \"T\": \"Texts.\"\n# Shows: them.\n";
constexpr const char* kTextsTop =
    "[body]\ncone = { mass = 0.1, height = 0.12, radius = 0.06 }\n"
    "[initial]\nmotion = \"euler\"\ntheta = \"30 deg\"\ntheta_dot = 0\nphi_dot = 0\n"
    "psi_dot = \"10 rev/s\"\n[simulation]\nduration = 0.05\ndt = \"5 ms\"\n";

// A TOML basic string of `text`.
std::string toml_quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

struct TextsOutcome {
  std::string check;  // "accepted" or the refusal from "k.toml" on
  bool plot_accepts = false;
};

TextsOutcome texts_outcome(const std::string& figure) {
  const toptrace::testing::TempDir dir("figure-texts");
  TextsOutcome out;
  FigureInput in;
  try {
    in = read_figure_input(dir.write("k.toml", std::string(kTextsHead) + kTextsTop + figure),
                           "k.toml");
    out.check = "accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    out.check = what.substr(what.find("k.toml"));
    return out;
  }
  try {
    plot::validate_figure(in.def().kind == scene::FigureKind::Series ? series_plot(in)
                                                                     : phase_plot(in));
    out.plot_accepts = true;
  } catch (const InputError&) {
  }
  return out;
}

TEST(FigureTexts, WhatThePlotWouldRefuseTheCheckRefusesFirstAtTheEntry) {
  const std::vector<std::string> texts = {"θ_{max}",
                                          "a_",
                                          "x^",
                                          "\\it{E}",
                                          "\\foo{x}",
                                          "{open",
                                          "close}",
                                          "\\dot{\\phi}",
                                          "a\\_b",
                                          "\xff\xfe",
                                          "é ok",
                                          std::string(300, 'x'),
                                          std::string(301, 'x')};
  for (const std::string& text : texts) {
    SCOPED_TRACE(text.substr(0, 40));
    // Every kind and key whose texts the plot draws: labels (legends), titles, and a curve's
    // legend made of its variant's values when there are no labels.
    const std::vector<std::string> figures = {
        "[figure]\nname = \"f\"\nkind = \"series\"\ny = [\"theta\"]\nlabels = [" +
            toml_quoted(text) + "]\n",
        "[figure]\nname = \"f\"\nkind = \"series\"\ny = [\"theta\"]\ntitles = [" +
            toml_quoted(text) + "]\n",
        "[figure]\nname = \"f\"\nkind = \"phase\"\nx = \"theta\"\ny = \"theta_dot\"\ntitles = [" +
            toml_quoted(text) + "]\n",
        "[figure]\nname = \"f\"\nkind = \"series\"\ny = [\"theta\"]\n[figure.vary]\ntitle = [" +
            toml_quoted(text) + ", \"b\"]\n",
    };
    for (const std::string& figure : figures) {
      SCOPED_TRACE(figure);
      const TextsOutcome o = texts_outcome(figure);
      EXPECT_EQ(o.check == "accepted", o.plot_accepts) << o.check;
      if (o.check != "accepted" && o.check.find("TOML syntax error") == std::string::npos) {
        const bool vary = figure.find("[figure.vary]") != std::string::npos;
        EXPECT_NE(o.check.find(vary ? ": figure.vary: curve 0's legend would be its values"
                                    : "k.toml:1"),  // line 18 or 19
                  std::string::npos)
            << o.check;
        if (!vary) {
          EXPECT_NE(o.check.find(figure.find("labels") != std::string::npos
                                     ? ": figure.labels[0]: found "
                                     : ": figure.titles[0]: found "),
                    std::string::npos)
              << o.check;
        }
      }
    }
  }
  EXPECT_EQ(texts_outcome("[figure]\nname = \"f\"\nkind = \"series\"\ny = [\"theta\"]\nlabels = "
                          "[\"a_\"]\n")
                .check,
            "k.toml:18:11: figure.labels[0]: found text that is not plot markup: nothing after "
            "'_' in \"a_\"; expected x_{sub}, x^{sup}, \\it{…}, \\bf{…}, \\dot{…}, and \\_ \\^ "
            "\\{ \\} \\\\ for those characters themselves");
  EXPECT_EQ(texts_outcome("[figure]\nname = \"f\"\nkind = \"series\"\ny = [\"theta\"]\ntitles = [" +
                          toml_quoted(std::string(301, 'x')) + "]\n")
                .check,
            "k.toml:18:11: figure.titles[0]: found a text of 301 bytes, expected at most 300 (one "
            "line of the figure; say more in the caption's # Shows: lines)");
}

// A 3D panel's title is markup, as a 2D plot's (issue 31: one markup for all text): "a_ {" is
// refused by `check` at its entry, "a\\_ \\{" draws those characters; its length is bounded.
TEST(FigureTexts, ThreeDimensionalPanelTitlesAreMarkupOfBoundedLength) {
  const toptrace::testing::TempDir dir("figure-texts");
  const auto read = [&](const std::string& title) {
    return read_figure_input(
        dir.write("k.toml", std::string(kTextsHead) + kTextsTop +
                                "[figure]\nname = \"f\"\nkind = \"trace-panels\"\ntitles = [" +
                                toml_quoted(title) + "]\n"),
        "k.toml");
  };
  EXPECT_EQ(read("a\\_ \\{").def().titles[0], "a\\_ \\{");
  try {
    read("a_ {");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "k.toml:17:11: figure.titles[0]: found text that is not plot markup"),
              std::string::npos)
        << e.what();
  }
  try {
    read(std::string(301, 'x'));
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find(
            "k.toml:17:11: figure.titles[0]: found a text of 301 bytes, expected at most 300"),
        std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace toptrace::figures
