// Table 1 recomputed: closed forms and integration agree to 1e-8 in every entry.
#include "physics/table1.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace toptrace::physics {

TEST(Table1, ClosedFormAndIntegrationAgreeInEveryEntry) {
  const auto rows = compute_table1();
  ASSERT_EQ(rows.size(), 8u);
  for (const Table1Row& r : rows) {
    for (const Table1Entry* e :
         {&r.theta_max_deg, &r.phi_dot0_rev_s, &r.phi_dot_at_theta_max_rev_s}) {
      ASSERT_TRUE(std::isfinite(e->integrated)) << "n = " << r.n;
      EXPECT_NEAR(e->closed_form, e->integrated, 1e-8) << "n = " << r.n;
    }
    EXPECT_NEAR(r.t_max_closed_form, r.t_max_integrated, 1e-8) << "n = " << r.n;
  }
}

TEST(Table1, RowsAreThePapersNAndPhiDot0IsNOver16) {
  const int ns[] = {1, 10, 13, 16, 20, 23, 25, 26};
  const auto rows = compute_table1();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].n, ns[i]);
    // (an10) for the cone of (an17): I3/(2I2 − I3) = 108/1728 = 1/16.
    EXPECT_NEAR(rows[i].phi_dot0_rev_s.closed_form, ns[i] / 16.0, 1e-14);
  }
}

TEST(Table1, FlagsExactlyTheValuesBeyondTheirPrintedRounding) {
  int flagged = 0;
  for (const Table1Row& r : compute_table1())
    for (const Table1Entry* e :
         {&r.theta_max_deg, &r.phi_dot0_rev_s, &r.phi_dot_at_theta_max_rev_s}) {
      const double half_unit = 0.5 * std::pow(10.0, -e->printed_decimals);
      EXPECT_EQ(e->flagged, std::abs(e->printed - e->closed_form) > half_unit * (1 + 1e-9))
          << "n = " << r.n;
      flagged += e->flagged;
    }
  EXPECT_GT(flagged, 0);  // the paper's table has rounding slips (see README)
}

}  // namespace toptrace::physics
