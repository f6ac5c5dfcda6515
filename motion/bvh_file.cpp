#include "motion/bvh_file.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string_view>

#include "motion/input_limits.hpp"
#include "motion/regular_file.hpp"
#include "motion/text_file.hpp"

namespace ergopop::motion {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

// Whitespace-separated words with their line numbers.
class Tokens {
 public:
  Tokens(const std::string& text, std::string file_name)
      : text_(text),
        file_(std::move(file_name)),
        last_line_(static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) +
                   (text.empty() || text.back() == '\n' ? 0 : 1)) {}

  [[nodiscard]] std::size_t line() const { return line_; }
  // At the end of the text, the error is on the file's last line.
  [[noreturn]] void fail(const std::string& message) const {
    throw std::invalid_argument(
        at_line(file_, std::max<std::size_t>(1, std::min(line_, last_line_)), message));
  }

  // The next word, or "" at the end of the text.
  std::string_view next() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    return std::string_view(text_).substr(start, pos_ - start);
  }
  std::string_view word(std::string_view what) {
    const std::string_view w = next();
    if (w.empty()) fail("the file ends early (truncated?); expected " + std::string(what));
    return w;
  }
  void expect(std::string_view keyword) {
    const std::string_view w = word(keyword);
    if (w != keyword) fail("expected '" + std::string(keyword) + "', found '" + escaped_for_message(w) + "'");
  }
  double number(std::string_view what) {
    const std::string_view w = word(what);
    const std::optional<double> v = finite_number(w);
    if (!v) fail(std::string(what) + ": '" + escaped_for_message(w) + "' is not a finite number");
    return *v;
  }
  // A number within [lo, hi] (motion/input_limits.hpp).
  double number_in(std::string_view what, double lo, double hi) {
    const std::string_view w = word(what);
    const std::optional<double> v = finite_number(w);
    if (!v) fail(std::string(what) + ": '" + escaped_for_message(w) + "' is not a finite number");
    if (*v < lo || *v > hi)
      fail(std::string(what) + ": " + std::string(w) + " is outside [" + format_number(lo) + ", " +
           format_number(hi) + "]");
    return *v;
  }
  // The rest of the current line (for the MOTION section, which is line-based), advancing past it.
  std::string_view rest_of_line() {
    const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
    const std::string_view rest = std::string_view(text_).substr(pos_, end - pos_);
    pos_ = end;
    return rest;
  }
  // Moves to the start of the next line; false at the end of the text.
  bool next_line() {
    if (pos_ >= text_.size()) return false;
    ++pos_;
    ++line_;
    return pos_ < text_.size();
  }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
  const std::string& text_;
  std::string file_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
  std::size_t last_line_;
};

BvhChannel parse_channel(Tokens& in) {
  const std::string_view w = in.word("a channel name");
  if (w == "Xposition") return BvhChannel::x_position;
  if (w == "Yposition") return BvhChannel::y_position;
  if (w == "Zposition") return BvhChannel::z_position;
  if (w == "Xrotation") return BvhChannel::x_rotation;
  if (w == "Yrotation") return BvhChannel::y_rotation;
  if (w == "Zrotation") return BvhChannel::z_rotation;
  in.fail("unknown channel '" + escaped_for_message(w) +
          "'; expected Xposition, Yposition, Zposition, Xrotation, " + "Yrotation or Zrotation");
}

Eigen::Vector3d parse_offset(Tokens& in) {
  in.expect("OFFSET");
  Eigen::Vector3d offset;
  for (int k = 0; k < 3; ++k) offset(k) = in.number_in("OFFSET", -kMaxBvhLength, kMaxBvhLength);
  return offset;
}

// After "ROOT name" or "JOINT name": "{ OFFSET x y z CHANNELS n names...", the node's children and "}" left.
void open_node(Tokens& in, BvhFile& bvh, std::string name, int parent) {
  const int index = static_cast<int>(bvh.nodes.size());
  bvh.nodes.push_back({std::move(name), parent, Eigen::Vector3d::Zero(), {}, bvh.channel_count});
  in.expect("{");
  bvh.nodes[index].offset = parse_offset(in);
  in.expect("CHANNELS");
  const double count = in.number("CHANNELS count");
  if (count != 0 && count != 1 && count != 2 && count != 3 && count != 4 && count != 5 && count != 6) {
    in.fail("CHANNELS count must be 0 to 6");
  }
  for (int k = 0; k < static_cast<int>(count); ++k) bvh.nodes[index].channels.push_back(parse_channel(in));
  bvh.channel_count += static_cast<int>(count);
}

// The hierarchy after "ROOT", read with a stack of the open nodes rather than by recursion, so that the depth
// of a file's nesting cannot exhaust the program's stack; a nesting deeper than kMaxBvhDepth is refused.
void parse_hierarchy(Tokens& in, BvhFile& bvh) {
  std::vector<int> open;  // the nodes whose '}' has not come yet, innermost last
  open_node(in, bvh, std::string(in.word("the root's name")), -1);
  open.push_back(0);
  while (!open.empty()) {
    const int index = open.back();
    const std::string_view w = in.word("JOINT, End Site or '}'");
    if (w == "}") {
      open.pop_back();
    } else if (w == "JOINT") {
      if (open.size() >= kMaxBvhDepth)
        in.fail("the hierarchy nests deeper than " + std::to_string(kMaxBvhDepth) +
                " levels; a skeleton is 10 to 25 levels deep");
      open_node(in, bvh, std::string(in.word("a joint name")), index);
      open.push_back(static_cast<int>(bvh.nodes.size()) - 1);
    } else if (w == "End") {
      in.expect("Site");
      in.expect("{");
      const Eigen::Vector3d offset = parse_offset(in);
      in.expect("}");
      bvh.nodes.push_back({bvh.nodes[index].name + "/End", index, offset, {}, bvh.channel_count});
    } else {
      in.fail("expected JOINT, End Site or '}', found '" + escaped_for_message(w) + "'");
    }
  }
}

Eigen::Matrix3d axis_rotation(BvhChannel channel, double deg) {
  const Eigen::Vector3d axis = channel == BvhChannel::x_rotation   ? Eigen::Vector3d::UnitX()
                               : channel == BvhChannel::y_rotation ? Eigen::Vector3d::UnitY()
                                                                   : Eigen::Vector3d::UnitZ();
  return Eigen::AngleAxisd(deg * kRadPerDeg, axis).toRotationMatrix();
}

}  // namespace

BvhFile parse_bvh(const std::string& text, const std::string& file_name) {
  BvhFile bvh;
  bvh.source = file_name;
  Tokens in(text, file_name);
  in.expect("HIERARCHY");
  in.expect("ROOT");
  parse_hierarchy(in, bvh);
  in.expect("MOTION");
  in.expect("Frames:");
  const double frames = in.number("Frames");
  if (frames == 0) in.fail("empty MOTION section (Frames: 0); expected at least one frame");
  if (frames < 1 || frames > static_cast<double>(kMaxMotionFrames) || frames != std::floor(frames)) {
    in.fail("Frames: " + format_number(frames) + " is not a frame count; expected a whole number from 1 to " +
            std::to_string(kMaxMotionFrames));
  }
  in.expect("Frame");
  in.expect("Time:");
  bvh.frame_time_s = in.number_in("Frame Time (s)", kMinMotionStep_s, kMaxBvhFrameTime_s);
  in.rest_of_line();
  const auto expected = static_cast<std::size_t>(frames);
  // Each channel's bound: an angle or a length (motion/input_limits.hpp).
  std::vector<double> limit(static_cast<std::size_t>(bvh.channel_count));
  for (const BvhNode& node : bvh.nodes)
    for (std::size_t k = 0; k < node.channels.size(); ++k)
      limit[static_cast<std::size_t>(node.first_channel) + k] =
          node.channels[k] == BvhChannel::x_position || node.channels[k] == BvhChannel::y_position ||
                  node.channels[k] == BvhChannel::z_position
              ? kMaxBvhLength
              : kMaxBvhRotation_deg;
  while (in.next_line()) {
    const std::string_view line = in.rest_of_line();
    std::vector<double> values;
    std::size_t start = 0;
    for (;;) {
      while (start < line.size() && (line[start] == ' ' || line[start] == '\t' || line[start] == '\r'))
        ++start;
      if (start >= line.size()) break;
      std::size_t end = start;
      while (end < line.size() && line[end] != ' ' && line[end] != '\t' && line[end] != '\r') ++end;
      const std::optional<double> v = finite_number(line.substr(start, end - start));
      if (!v)
        in.fail("frame " + std::to_string(bvh.frames.size() + 1) + ": '" +
                escaped_for_message(line.substr(start, end - start)) + "' is not a finite number");
      if (values.size() < limit.size() && std::abs(*v) > limit[values.size()])
        in.fail("frame " + std::to_string(bvh.frames.size() + 1) + ", value " +
                std::to_string(values.size() + 1) + ": " + std::string(line.substr(start, end - start)) +
                " is outside ±" + format_number(limit[values.size()]) +
                (limit[values.size()] == kMaxBvhLength ? " (a position, in the file's unit)"
                                                       : " (a rotation, degrees)"));
      values.push_back(*v);
      start = end;
    }
    if (values.empty()) continue;
    if (bvh.frames.size() == expected)
      in.fail("more frames than the " + std::to_string(expected) + " of Frames:");
    if (values.size() != static_cast<std::size_t>(bvh.channel_count)) {
      in.fail("frame " + std::to_string(bvh.frames.size() + 1) + " has " + std::to_string(values.size()) +
              " values; the hierarchy declares " + std::to_string(bvh.channel_count) + " channels");
    }
    bvh.frames.push_back(std::move(values));
  }
  if (bvh.frames.size() != expected) {
    in.fail("truncated: Frames: says " + std::to_string(expected) + ", the file holds " +
            std::to_string(bvh.frames.size()));
  }
  return bvh;
}

BvhFile load_bvh_file(const std::string& path) { return parse_bvh(read_motion_text_file(path), path); }

std::vector<Eigen::Vector3d> bvh_positions(const BvhFile& bvh, const std::vector<double>& channel_values) {
  std::vector<Eigen::Vector3d> position(bvh.nodes.size());
  std::vector<Eigen::Matrix3d> rotation(bvh.nodes.size());
  for (std::size_t n = 0; n < bvh.nodes.size(); ++n) {
    const BvhNode& node = bvh.nodes[n];
    Eigen::Vector3d translation = node.offset;
    Eigen::Matrix3d local = Eigen::Matrix3d::Identity();
    for (std::size_t k = 0; k < node.channels.size(); ++k) {
      const double v = channel_values[static_cast<std::size_t>(node.first_channel) + k];
      switch (node.channels[k]) {
        case BvhChannel::x_position:
          translation.x() += v;
          break;
        case BvhChannel::y_position:
          translation.y() += v;
          break;
        case BvhChannel::z_position:
          translation.z() += v;
          break;
        default:
          local = local * axis_rotation(node.channels[k], v);
      }
    }
    if (node.parent < 0) {
      position[n] = translation;
      rotation[n] = local;
    } else {
      const auto p = static_cast<std::size_t>(node.parent);
      position[n] = position[p] + rotation[p] * translation;
      rotation[n] = rotation[p] * local;
    }
  }
  return position;
}

}  // namespace ergopop::motion
