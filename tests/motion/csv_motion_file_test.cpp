// The CSV motion reader: joint columns in degrees, load columns per body point, and every malformed file
// rejected with file:line and what was wrong.
#include "motion/csv_motion_file.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <stdexcept>
#include <string>

#include "motion/input_limits.hpp"

namespace ergopop::motion {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

std::string error_of(const std::string& text) {
  try {
    parse_csv_motion(text, "clip.csv");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(CsvMotionFile, ReadsJointsInDegreesAndLoadsPerPoint) {
  const MotionClip clip = parse_csv_motion(
      "# exported by hand\n"
      "time_s, right_elbow_flexion ,right_hand_force_z_n,right_hand_force_x_n,left_hand_moment_y_nm\n"
      "\n"
      "0.0, 90, -24.525, 3, 0.5\n"
      "0.04,45.5,0,+1e1,-2\n",
      "clip.csv");
  ASSERT_EQ(clip.frame_count(), 2u);
  EXPECT_EQ(clip.source, "clip.csv");
  EXPECT_DOUBLE_EQ(clip.time_s[1], 0.04);
  const int elbow = models::joint_index("right_elbow_flexion");
  EXPECT_DOUBLE_EQ(clip.angle_rad[0](elbow), 90 * kRadPerDeg);
  EXPECT_DOUBLE_EQ(clip.angle_rad[1](elbow), 45.5 * kRadPerDeg);
  EXPECT_TRUE(clip.recorded[elbow]);
  EXPECT_FALSE(clip.recorded[models::joint_index("left_elbow_flexion")]);
  EXPECT_DOUBLE_EQ(clip.angle_rad[1].cwiseAbs().sum(), 45.5 * kRadPerDeg);  // the other joints stay at 0
  ASSERT_EQ(clip.loads[0].size(), 2u);  // one load per named point, in the header's order
  EXPECT_EQ(clip.loads[0][0].point, "right_hand");
  EXPECT_EQ(clip.loads[0][0].force_world_n, Eigen::Vector3d(3, 0, -24.525));
  EXPECT_EQ(clip.loads[1][0].force_world_n, Eigen::Vector3d(10, 0, 0));
  EXPECT_EQ(clip.loads[0][1].point, "left_hand");
  EXPECT_EQ(clip.loads[1][1].moment_world_nm, Eigen::Vector3d(0, -2, 0));
  EXPECT_EQ(clip.loads[1][1].force_world_n, Eigen::Vector3d::Zero());
}

TEST(CsvMotionFile, MalformedFilesNameTheLineAndTheFault) {
  const std::string header = "time_s,right_elbow_flexion\n";
  const std::pair<std::string, std::string> cases[] = {
      {header + "0,1\n0.1,nan\n", "clip.csv:3: column right_elbow_flexion: 'nan' is not a finite number"},
      {header + "0,1\n0.1,inf\n", "clip.csv:3: column right_elbow_flexion: 'inf'"},
      {header + "0,abc\n", "clip.csv:2: column right_elbow_flexion: 'abc'"},
      {header + "0,1\n0.1\n", "clip.csv:3: expected 2 values (as the header), found 1"},
      {header + "0,1\n0.1,2,3\n", "clip.csv:3: expected 2 values (as the header), found 3"},
      {header + "0,1\n0.1,2\n0.1,3\n", "clip.csv:4: time_s 0.1 does not increase"},
      {header + "0,1\n1e-300,2\n", "clip.csv:3: time_s 1e-300 does not increase by at least 0.0001 s"},
      {header + "0,1\n0.00009,2\n", "clip.csv:3: time_s 0.00009 does not increase by at least"},
      {header + "1e7,1\n", "clip.csv:2: column time_s: 1e7 is outside [-1e+06, 1e+06] s"},
      // right_elbow_flexion's range is [0, 150] degrees (models/joint_table.cpp), 45 either side allowed.
      {header + "0,195.5\n", "clip.csv:2: column right_elbow_flexion: 195.5 is outside [-45, 195] degrees"},
      {header + "0,-45.5\n", "clip.csv:2: column right_elbow_flexion: -45.5 is outside [-45, 195]"},
      {header + "0,1e300\n", "clip.csv:2: column right_elbow_flexion: 1e300 is outside"},
      {"time_s,right_hand_force_z_n\n0,-1e9\n",
       "clip.csv:2: column right_hand_force_z_n: -1e9 is outside [-10000, 10000] N"},
      {"time_s,right_hand_moment_x_nm\n0,2001\n",
       "clip.csv:2: column right_hand_moment_x_nm: 2001 is outside"},
      {header + "0,1" + '\0' + "\n", "clip.csv:2: column right_elbow_flexion: '1\\0' is not a finite number"},
      {"\xEF\xBB\xBFtime_s,right_elbow_flexion\n0,1\n",
       "clip.csv:1: the first column must be time_s, not '<byte-order mark>time_s'"},
      {header + "0,1\n0.2,2\n0.1,3\n", "clip.csv:4: time_s 0.1 does not increase"},
      {header + "0,\n", "clip.csv:2: column right_elbow_flexion: '' is not a finite number"},
      {"time_s,right_elbow_flexon\n0,1\n",
       "clip.csv:1: unknown column 'right_elbow_flexon'; expected a joint"},
      {"time_s,right_paw_force_z_n\n0,1\n", "clip.csv:1: unknown column 'right_paw_force_z_n'"},
      {"time_s,right_hand_force_w_n\n0,1\n", "clip.csv:1: unknown column 'right_hand_force_w_n'"},
      {"# c\nright_elbow_flexion,time_s\n0,1\n", "clip.csv:2: the first column must be time_s"},
      {"time_s,right_elbow_flexion,right_elbow_flexion\n0,1,1\n",
       "clip.csv:1: column 'right_elbow_flexion' appears twice"},
      {header, "clip.csv:1: no frames after the header"},
      {"# only a comment\n", "clip.csv: empty file"},
  };
  for (const auto& [text, expected] : cases) {
    EXPECT_NE(error_of(text).find(expected), std::string::npos) << text << " -> " << error_of(text);
  }
}

// Every range check passes exactly at its bound: the edges of the elbow's widened range, the smallest step.
TEST(CsvMotionFile, ValuesAtTheirBoundsAreRead) {
  const MotionClip clip = parse_csv_motion(
      "time_s,right_elbow_flexion,right_hand_force_z_n\n0,-45,-10000\n0.0001,195,10000\n", "clip.csv");
  ASSERT_EQ(clip.frame_count(), 2U);
  EXPECT_DOUBLE_EQ(clip.angle_rad[1](models::joint_index("right_elbow_flexion")), 195 * kRadPerDeg);
}

// More frames than kMaxMotionFrames are refused on the first frame past it, before the rest is read.
TEST(CsvMotionFile, FramesPastTheLimitAreRefused) {
  std::string text = "time_s,right_elbow_flexion\n";
  text.reserve(16 * (kMaxMotionFrames + 2));
  for (std::size_t i = 0; i <= kMaxMotionFrames; ++i) text += std::to_string(i) + ",1\n";
  EXPECT_EQ(error_of(text),
            "clip.csv:500002: more than 500000 frames; a motion file holds at most that many");
}

TEST(CsvMotionFile, MissingFileIsAnErrorNamingIt) {
  EXPECT_THROW(load_csv_motion_file("/nonexistent/clip.csv"), std::invalid_argument);
}

}  // namespace
}  // namespace ergopop::motion
