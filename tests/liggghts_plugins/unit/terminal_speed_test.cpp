// Unit tests of the terminal speed used by the advisor's default impact speed
// (liggghts_plugins/advisor/terminal_speed.h).  References: the spec's
// derived values (physics-and-cases.md section 2: Schiller-Naumann gives
// 1.94 and 2.96 m/s for 0.388 and 0.596 mm fines of 1369 kg/m3 in air of
// 1.2 kg/m3, 1.8e-5 Pa s), and Stokes' law in the creeping-flow limit.
#include "advisor/terminal_speed.h"

#include <gtest/gtest.h>

namespace
{

using namespace bedflow::advisor;

TEST(TerminalSpeed, StudyFines)
{
    EXPECT_NEAR(terminalSpeed(0.000388, 1369.0, 1.2, 1.8e-5), 1.94, 0.01);
    EXPECT_NEAR(terminalSpeed(0.000596, 1369.0, 1.2, 1.8e-5), 2.96, 0.01);
}

TEST(TerminalSpeed, StokesLimitForTinySpheres)
{
    // v = (rho_p - rho_f) g d^2 / (18 mu) when Re << 1 (here Re ~ 1e-4; the
    // 0.15 Re^0.687 correction is ~3e-4)
    const double d = 5e-6, v = terminalSpeed(d, 2500.0, 1.2, 1.8e-5);
    EXPECT_NEAR(v / ((2500.0 - 1.2) * 9.81 * d * d / (18.0 * 1.8e-5)), 1.0, 1e-3);
}

TEST(TerminalSpeed, DragCoefficientBranches)
{
    EXPECT_DOUBLE_EQ(schillerNaumannDragCoefficient(2000.0), 0.44);
    EXPECT_NEAR(schillerNaumannDragCoefficient(1.0), 24.0 * 1.15, 1e-12);
}

}  // namespace
