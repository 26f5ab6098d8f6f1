// The label markup: runs, PLplot escapes, and the errors for malformed text.
#include "plot/markup.hpp"

#include <gtest/gtest.h>

#include "util/error.hpp"

namespace toptrace::plot {
namespace {

using Runs = std::vector<TextRun>;

TEST(Markup, SubscriptGroupBecomesOneRunBelowTheBaseline) {
  EXPECT_EQ(parse_markup("U_{eff}(θ)", "t"),
            (Runs{{"U", 0, false, false}, {"eff", -1, false, false}, {"(θ)", 0, false, false}}));
  EXPECT_EQ(to_plplot("U_{eff}(θ)", "t"), "U#deff#u(θ)");
}

TEST(Markup, SingleCharacterScriptsTakeOneUtf8Character) {
  EXPECT_EQ(to_plplot("γ_crit", "t"), "γ#dc#urit");
  EXPECT_EQ(to_plplot("x^2 + θ_θ", "t"), "x#u2#d + θ#dθ#u");
  EXPECT_EQ(to_plplot("10^{−6}", "t"), "10#u−6#d");
}

TEST(Markup, ScriptLevelsAddUpAsInPlplot) {
  // Up then down is the base line again (PLplot's #u and #d are relative moves, not TeX's
  // nested scripts): the 1 of e^{x_1} sits on the base line, in the base size.
  EXPECT_EQ(to_plplot("e^{x_1}", "t"), "e#ux#d1");
  EXPECT_EQ(to_plplot("e^{x^2}", "t"), "e#ux#u2#d#d");
  const Runs runs = parse_markup("e^{x_1}", "t");
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[2].level, 0);
  EXPECT_EQ(runs[2].text, "1");
}

TEST(Markup, DotAddsTheCombiningDotAfterItsArgument) {
  EXPECT_EQ(to_plplot("\\dot{φ} (rad/s)", "t"), "φ\xCC\x87 (rad/s)");
}

TEST(Markup, FontCommandsSwitchAndRestore) {
  EXPECT_EQ(to_plplot("\\bf{(a)} \\it{γ}", "t"), "#<bold/>(a)#<medium/> #<italic/>γ");
  EXPECT_EQ(to_plplot("\\it{x}y", "t"), "#<italic/>x#<upright/>y");
}

TEST(Markup, PlplotEscapeCharacterAndMarkupCharactersAreLiteralWhenEscaped) {
  EXPECT_EQ(to_plplot("#1", "t"), "##1");
  EXPECT_EQ(to_plplot("a\\_b\\^c\\{\\}\\\\", "t"), "a_b^c{}\\");
}

TEST(Markup, MalformedTextIsRefusedWithWhereAndWhat) {
  auto message = [](const std::string& text) {
    try {
      parse_markup(text, "figure.panels[0].x.label");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(message("x_"), "figure.panels[0].x.label: nothing after '_' in \"x_\"");
  EXPECT_EQ(message("U_{eff"), "figure.panels[0].x.label: missing '}' in \"U_{eff\"");
  EXPECT_EQ(message("a}"), "figure.panels[0].x.label: unmatched '}' in \"a}\"");
  EXPECT_NE(message("\\frac{1}{2}").find("unknown command '\\frac'"), std::string::npos);
  EXPECT_NE(message("\\dot x").find("'\\dot' needs a {group}"), std::string::npos);
  EXPECT_NE(message("bad \xFF byte").find("invalid UTF-8"), std::string::npos);
}

// The parser recurses once per group or script: nesting is bounded, so no text (the scene's
// checks parse texts of any length) can exhaust the stack; markup_problem says what parse_markup
// would, without the place.
TEST(Markup, NestingIsBoundedAndTheProblemIsSaidAlike) {
  const std::string deep(31, '{'), deeper(32, '{');  // x is the 32nd level, or the 33rd
  EXPECT_EQ(markup_problem(deep + "x" + std::string(31, '}')), std::nullopt);
  EXPECT_EQ(markup_problem(deeper + "x" + std::string(32, '}')),
            "groups and scripts nested deeper than 32 in \"" + deeper + "x" + std::string(32, '}') +
                "\"");
  const std::string million(1000000, '^');
  EXPECT_EQ(markup_problem(million).value_or("").substr(0, 41),
            "groups and scripts nested deeper than 32 ");
  EXPECT_EQ(markup_problem("x_"), "nothing after '_' in \"x_\"");
  EXPECT_EQ(markup_problem("U_{eff}(θ)"), std::nullopt);
}

TEST(Markup, ScriptScaleShrinksByThreeQuartersPerLevel) {
  EXPECT_DOUBLE_EQ(script_scale(0), 1.0);
  EXPECT_DOUBLE_EQ(script_scale(-1), 0.75);
  EXPECT_DOUBLE_EQ(script_scale(2), 0.5625);
}

}  // namespace
}  // namespace toptrace::plot
