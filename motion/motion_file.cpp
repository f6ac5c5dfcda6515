#include "motion/motion_file.hpp"

#include <stdexcept>

#include "motion/csv_motion_file.hpp"

namespace ergopop::motion {
namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

bool is_bvh_file_name(const std::string& path) { return ends_with(path, ".bvh") || ends_with(path, ".BVH"); }

MotionClip load_motion_file(const std::string& path, const BvhOptions& bvh_options) {
  if (ends_with(path, ".csv") || ends_with(path, ".CSV")) return load_csv_motion_file(path);
  if (is_bvh_file_name(path)) return load_bvh_motion_file(path, bvh_options);
  throw std::invalid_argument(
      path + ": unknown motion file type; expected .csv (joint angles) or .bvh (motion capture)");
}

}  // namespace ergopop::motion
