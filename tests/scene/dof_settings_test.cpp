// Depth-of-field settings (src/focal/scene/dof_settings.h): the defaults a scene starts
// from and the mode labels scene files and the command line use.
#include <gtest/gtest.h>

#include <optional>

#include <focal/scene/dof_settings.h>

namespace focal {

TEST(DofSettings, DefaultsAreOffAndSharp) {
  const DofSettings d;
  EXPECT_FALSE(d.enabled);
  EXPECT_EQ(d.mode, DofMode::paper);
  EXPECT_FALSE(d.focus.has_value()) << "unset focus: the volume's centre";
  EXPECT_EQ(d.rate, 0.0) << "R = 0: no circle of confusion";
  EXPECT_EQ(d.grid, 2) << "the paper's 2 x 2 sample grid";
}

TEST(DofModeLabels, RoundTrip) {
  for (const auto& [mode, label] : EnumLabels<DofMode>::table) {
    EXPECT_EQ(to_string(mode), label);
    EXPECT_EQ(parse_enum<DofMode>(label), mode);
  }
  EXPECT_EQ(to_string(DofMode::paper), "paper");
  EXPECT_EQ(to_string(DofMode::calibrated), "calibrated");
  EXPECT_EQ(parse_enum<DofMode>("Paper"), std::nullopt) << "labels are case-sensitive";
  EXPECT_EQ(enum_choices<DofMode>(), "paper|calibrated");
}

} // namespace focal
