// The BVH reader: channel order and offsets by hand calculation, End Sites, and malformed files rejected
// with file:line and what was wrong.
#include "motion/bvh_file.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "motion/input_limits.hpp"

namespace ergopop::motion {
namespace {

std::string two_nodes(const std::string& channels, const std::string& motion) {
  return "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS " + channels +
         "\n  JOINT Arm\n  {\n    OFFSET 0 1 0\n    CHANNELS 0\n    End Site\n    {\n      OFFSET 0 0 2\n    "
         "}\n  }\n}\n"
         "MOTION\n" +
         motion;
}

std::string error_of(const std::string& text) {
  try {
    parse_bvh(text, "clip.bvh");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(BvhFile, ChannelsComposeInTheirListedOrder) {
  // Hand calculation: Rz(90°)·Rx(90°) takes Arm's offset (0, 1, 0) to Rz(90°)(0, 0, 1) = (0, 0, 1), and the
  // End Site's (0, 0, 2) to Rz(90°)(0, -2, 0) = (2, 0, 0); Rx(90°)·Rz(90°) takes (0, 1, 0) to
  // Rx(90°)(-1, 0, 0) = (-1, 0, 0). Position channels add to the root's offset.
  const BvhFile zx = parse_bvh(two_nodes("5 Xposition Yposition Zposition Zrotation Xrotation",
                                         "Frames: 1\nFrame Time: 0.5\n1 2 3 90 90\n"),
                               "clip.bvh");
  ASSERT_EQ(zx.nodes.size(), 3u);
  EXPECT_EQ(zx.nodes[2].name, "Arm/End");
  EXPECT_EQ(zx.channel_count, 5);
  EXPECT_DOUBLE_EQ(zx.frame_time_s, 0.5);
  const std::vector<Eigen::Vector3d> p = bvh_positions(zx, zx.frames[0]);
  EXPECT_LT((p[0] - Eigen::Vector3d(1, 2, 3)).norm(), 1e-12);
  EXPECT_LT((p[1] - Eigen::Vector3d(1, 2, 4)).norm(), 1e-12);
  EXPECT_LT((p[2] - Eigen::Vector3d(3, 2, 4)).norm(), 1e-12);
  const BvhFile xz = parse_bvh(
      two_nodes("3 Xrotation Zrotation Yrotation", "Frames: 1\nFrame Time: 0.5\n90 90 0\n"), "clip.bvh");
  EXPECT_LT((bvh_positions(xz, xz.frames[0])[1] - Eigen::Vector3d(-1, 0, 0)).norm(), 1e-12);
  // Rest pose: every channel 0, the offsets alone.
  EXPECT_LT((bvh_positions(xz, {0, 0, 0})[2] - Eigen::Vector3d(0, 1, 2)).norm(), 1e-12);
}

TEST(BvhFile, MalformedFilesNameTheLineAndTheFault) {
  const std::string ch = "3 Zrotation Xrotation Yrotation";
  const std::pair<std::string, std::string> cases[] = {
      {two_nodes(ch, "Frames: 2\nFrame Time: 0.1\n1 2 3\n1 2\n"),
       "clip.bvh:20: frame 2 has 2 values; the hierarchy declares 3"},
      {two_nodes(ch, "Frames: 2\nFrame Time: 0.1\n1 2 3\n"),
       "clip.bvh:19: truncated: Frames: says 2, the file holds 1"},
      {two_nodes(ch, "Frames: 1\nFrame Time: 0.1\n1 nan 3\n"),
       "clip.bvh:19: frame 1: 'nan' is not a finite number"},
      {two_nodes(ch, "Frames: 1\nFrame Time: 0.1\n1 2 3\n4 5 6\n"),
       "clip.bvh:20: more frames than the 1 of Frames:"},
      {two_nodes(ch, "Frames: 0\nFrame Time: 0.1\n"), "clip.bvh:17: empty MOTION section (Frames: 0)"},
      {two_nodes(ch, "Frames: -5\nFrame Time: 0.1\n"),
       "clip.bvh:17: Frames: -5 is not a frame count; expected a whole number from 1 to 500000"},
      {two_nodes(ch, "Frames: 1.5\nFrame Time: 0.1\n"), "clip.bvh:17: Frames: 1.5 is not a frame count"},
      {two_nodes(ch, "Frames: 500001\nFrame Time: 0.1\n"), "clip.bvh:17: Frames: 500001 is not a frame"},
      {two_nodes(ch, "Frames: 1\nFrame Time: 0\n1 2 3\n"),
       "clip.bvh:18: Frame Time (s): 0 is outside [0.0001, 10]"},
      {two_nodes(ch, "Frames: 1\nFrame Time: 1e-300\n1 2 3\n"), "clip.bvh:18: Frame Time (s): 1e-300 is"},
      {two_nodes(ch, "Frames: 1\nFrame Time: 1e300\n1 2 3\n"), "clip.bvh:18: Frame Time (s): 1e300 is"},
      {two_nodes(ch, "Frames: 1\nFrame Time: 0.1\n1 3601 3\n"),
       "clip.bvh:19: frame 1, value 2: 3601 is outside ±3600 (a rotation, degrees)"},
      {two_nodes("1 Xposition", "Frames: 1\nFrame Time: 0.1\n-1e300\n"),
       "clip.bvh:19: frame 1, value 1: -1e300 is outside ±100000 (a position, in the file's unit)"},
      {"HIERARCHY\nROOT Hips\n{\n  OFFSET 0 1e300 0\n}",
       "clip.bvh:4: OFFSET: 1e300 is outside [-100000, 100000]"},
      {two_nodes(ch, "Frames: 1\nFrame Time: 0.1\n1 2\x01 3\n"), "clip.bvh:19: frame 1: '2\\x01' is not"},
      {std::string("HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0") + '\0' + " 0\n}",
       "clip.bvh:4: OFFSET: '0\\0' is not a finite number"},
      {"\xEF\xBB\xBFHIERARCHY\n", "clip.bvh:1: expected 'HIERARCHY', found '<byte-order mark>HIERARCHY'"},
      {two_nodes("3 Zrotation Wrotation Yrotation", "Frames: 1\nFrame Time: 0.1\n1 2 3\n"),
       "clip.bvh:5: unknown channel 'Wrotation'"},
      {"HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n",
       "clip.bvh:4: the file ends early (truncated?); expected OFFSET"},
      {"HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 x\n}", "clip.bvh:4: OFFSET: 'x' is not a finite number"},
      {"HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 0\n  Joint A\n",
       "clip.bvh:6: expected JOINT, End Site or '}', found 'Joint'"},
      {"MOTION\n", "clip.bvh:1: expected 'HIERARCHY', found 'MOTION'"},
      {"HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 0\n}\n",
       "clip.bvh:6: the file ends early (truncated?); expected MOTION"},
  };
  for (const auto& [text, expected] : cases) {
    EXPECT_NE(error_of(text).find(expected), std::string::npos) << expected << " -> " << error_of(text);
  }
}

// A hierarchy of `depth` nested joints, the root with one channel, one End Site at the bottom, and one frame.
std::string nested(std::size_t depth) {
  std::string text = "HIERARCHY\nROOT J0\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n";
  for (std::size_t k = 1; k < depth; ++k)
    text += "JOINT J" + std::to_string(k) + "\n{\nOFFSET 0 1 0\nCHANNELS 0\n";
  text += "End Site\n{\nOFFSET 0 1 0\n}\n";
  for (std::size_t k = 0; k < depth; ++k) text += "}\n";
  return text + "MOTION\nFrames: 1\nFrame Time: 0.1\n0\n";
}

// The reader keeps its own stack of open nodes: a 40,000-level file (1.6 MB), which overflowed the call stack
// of the recursive reader (SIGSEGV), is refused at the first JOINT past the limit, on line 5 + 4 · 255 + 1 =
// 1026 (the root takes 5 lines, each level 4), and the deepest allowed file reads with every node's parent
// the one above it.
TEST(BvhFile, DeepNestingIsRefusedWithoutRecursion) {
  EXPECT_EQ(error_of(nested(40'000)),
            "clip.bvh:1026: the hierarchy nests deeper than 256 levels; a skeleton is 10 to 25 levels deep");
  const BvhFile deepest = parse_bvh(nested(kMaxBvhDepth), "clip.bvh");
  ASSERT_EQ(deepest.nodes.size(), kMaxBvhDepth + 1);
  for (std::size_t k = 1; k < deepest.nodes.size(); ++k) EXPECT_EQ(deepest.nodes[k].parent, int(k) - 1);
  // The End Site at the bottom: 256 offsets of 1 above the root (the root's own offset is 0).
  EXPECT_DOUBLE_EQ(bvh_positions(deepest, {0.0}).back().y(), double(kMaxBvhDepth));
}

}  // namespace
}  // namespace ergopop::motion
