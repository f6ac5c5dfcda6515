#pragma once
// A BVH motion-capture file (Biovision Hierarchy): the HIERARCHY (ROOT, JOINT and End Site nodes, each with
// its OFFSET from its parent and its CHANNELS, in any order and number: rotation-only, 6-channel or none) and
// the MOTION section (Frames, Frame Time, then one line of channel values per frame, in the order the
// hierarchy declares them). Angles in degrees; offsets and positions in the file's unit.
//
// A node's transform relative to its parent is Trans(offset + position channels) · R, R being the product of
// its rotation channels in the order listed (e.g. "Zrotation Xrotation Yrotation" gives Rz·Rx·Ry): the
// convention of the Biovision format as the public exporters write it.
//
// Errors name `file:line:` and what was wrong: a missing brace or keyword, an unknown channel, a truncated
// file, a frame with too few or too many values, an empty MOTION section, a value that is not a finite
// number, and a number past its bound (motion/input_limits.hpp: OFFSET and position channels, rotation
// channels, Frames, Frame Time, nesting deeper than kMaxBvhDepth). The hierarchy is read with a stack of its
// own, not by recursion, so no file can exhaust the program's stack.
#include <Eigen/Core>

#include <string>
#include <vector>

namespace ergopop::motion {

enum class BvhChannel { x_position, y_position, z_position, x_rotation, y_rotation, z_rotation };

struct BvhNode {
  std::string name;  // an End Site is named "<parent>/End"
  int parent = -1;   // index in BvhFile::nodes, -1 for the root
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  std::vector<BvhChannel> channels;
  int first_channel = 0;  // index of its first value in a frame
};

struct BvhFile {
  std::string source;
  std::vector<BvhNode> nodes;  // parents before children
  int channel_count = 0;
  double frame_time_s = 0.0;
  std::vector<std::vector<double>> frames;  // channel values per frame
};

// Parses `text`, the contents of `file_name`. Throws std::invalid_argument.
BvhFile parse_bvh(const std::string& text, const std::string& file_name);
BvhFile load_bvh_file(const std::string& path);

// World position of every node at a frame (rest pose: every channel 0), in the file's axes and unit.
std::vector<Eigen::Vector3d> bvh_positions(const BvhFile& bvh, const std::vector<double>& channel_values);

}  // namespace ergopop::motion
