// libFuzzer target: any bytes as a BVH mapping file (`ergopop torques FILE.bvh --bvh-mapping MAP`): the
// mapping's reader, then its landmarks resolved against a two-node skeleton. A mapping, or the
// std::invalid_argument by which the motion layer refuses a file (bad input, exit 2), are the only acceptable
// outcomes.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "motion/bvh_file.hpp"
#include "motion/bvh_mapping.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  static const ergopop::motion::BvhFile skeleton = ergopop::motion::parse_bvh(
      "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\nJOINT Spine\n{\n"
      "OFFSET 0 10 0\nCHANNELS 3 Zrotation Xrotation Yrotation\nEnd Site\n{\nOFFSET 0 10 0\n}\n}\n}\n"
      "MOTION\nFrames: 1\nFrame Time: 0.1\n0 0 0 0 0 0\n",
      "skeleton.bvh");
  try {
    const ergopop::motion::BvhMapping mapping = ergopop::motion::parse_bvh_mapping(text, "fuzz_mapping.txt");
    (void)ergopop::motion::resolve_landmarks(skeleton, mapping, "fuzz_mapping.txt");
  } catch (const std::invalid_argument&) {
    // Refused with a message.
  }
  return 0;
}
