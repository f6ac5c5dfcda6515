#pragma once
// Joint angles over time from a CSV file, as exported by a motion-analysis tool:
//
//   # comment lines and blank lines are skipped
//   time_s,right_shoulder_flexion,right_elbow_flexion,right_hand_force_z_n
//   0.00,0,0,0
//   0.04,5.2,10.1,-24.525
//
// The header names `time_s` first, then any of the body model's joint names (models/joint_table.cpp), in
// degrees with the posture file's anatomical sign; joints not named stay at 0. A load column is
// `<point>_force_{x,y,z}_n` (N) or `<point>_moment_{x,y,z}_nm` (N·m) for a body point of
// models/body_point.hpp, world axes (X forward, Y left, Z up); the components a file leaves out are 0.
// Separators are commas; spaces around a value are allowed.
//
// Errors name `file:line:` and what was wrong, and nothing of the file is returned: a missing or repeated
// column, an unknown name, a row with too few or too many values, a value that is not a finite number (NaN,
// inf, text), a value outside its bound (motion/input_limits.hpp: an angle more than kJointRangeMargin_deg
// past the joint's range of motion, a load past the posture file's bounds, a time past ±kMaxMotionTime_s),
// a time that does not increase by at least kMinMotionStep_s, and more than kMaxMotionFrames frames. The
// margin, not the range itself: a recording is a measurement, and joint_table.cpp's ranges are typical
// values.
#include <string>

#include "motion/motion_clip.hpp"

namespace ergopop::motion {

// Parses `text`, the contents of the file `file_name` (for messages). Throws std::invalid_argument.
MotionClip parse_csv_motion(const std::string& text, const std::string& file_name);
// Reads and parses a CSV motion file; a missing or unreadable file is an error naming it.
MotionClip load_csv_motion_file(const std::string& path);

}  // namespace ergopop::motion
