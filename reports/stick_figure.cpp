#include "reports/stick_figure.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "models/forward_kinematics.hpp"
#include "models/segment_table.hpp"
#include "reports/table_formats.hpp"

namespace ergopop::reports {

namespace {

constexpr double kViewWidth = 340.0;      // SVG units per view
constexpr double kMinViewHeight = 420.0;  // a standing body with room for the title
// Above the highest segment end: the head's circle and the view's title.
constexpr double kHeadroom = 60.0;
constexpr double kPixelsPerMetre = 190.0;
// Arrow length per newton of load: a 24.5 N half-drill reads as 0.25 m, a tenth of a newton still shows.
constexpr double kArrowMetresPerNewton = 0.01;
constexpr double kMaxArrowMetres = 0.5;

std::string num(double v) { return fmt::format("{:.2f}", v); }

// World point to one view: front uses (Y, Z), side (X, Z); screen y grows downwards.
struct View {
  double offset_x;
  bool side;
  double floor_z;
  double height;  // of the figure, SVG units: taller than kMinViewHeight when the hands reach overhead
  [[nodiscard]] double x(const Eigen::Vector3d& p) const {
    return offset_x + kViewWidth / 2 + kPixelsPerMetre * (side ? p.x() : p.y());
  }
  [[nodiscard]] double y(const Eigen::Vector3d& p) const {
    return height - 30 - kPixelsPerMetre * (p.z() - floor_z);
  }
};

void draw_view(std::string& out, const View& v, const std::string& title,
               const std::vector<SegmentLine>& lines, const std::vector<SegmentLine>& girdles,
               const std::vector<models::ExternalWrench>& loads, const models::FramePoses& poses,
               const models::BodyModel& body) {
  out += fmt::format(
      "<text x=\"{}\" y=\"20\" text-anchor=\"middle\" font-size=\"14\" font-weight=\"bold\">{}</text>\n",
      num(v.offset_x + kViewWidth / 2), html_escape(title));
  out += fmt::format(
      "<path class=\"floor\" d=\"M{} {}L{} {}\" stroke=\"rgb(150,150,150)\" stroke-width=\"1\"/>\n",
      num(v.offset_x + 20), num(v.height - 30), num(v.offset_x + kViewWidth - 20), num(v.height - 30));
  // The segments and the girdles that join them to the trunk: one black path each, told apart by class.
  const auto draw_lines = [&](const char* css_class, const std::vector<SegmentLine>& segments) {
    std::string d;
    for (const SegmentLine& s : segments)
      d += fmt::format("M{} {}L{} {}", num(v.x(s.start_m)), num(v.y(s.start_m)), num(v.x(s.end_m)),
                       num(v.y(s.end_m)));
    out += fmt::format(
        "<path class=\"{}\" d=\"{}\" stroke=\"black\" stroke-width=\"4\" stroke-linecap=\"round\" "
        "fill=\"none\"/>\n",
        css_class, d);
  };
  draw_lines("segments", lines);
  draw_lines("girdles", girdles);
  const models::Segment& head = body.segment("head");
  const Eigen::Vector3d head_centre =
      poses[head.joint].origin_m + poses[head.joint].rotation * head.com_local_m;
  out += fmt::format(
      "<circle class=\"head\" cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"white\" stroke=\"black\" "
      "stroke-width=\"3\"/>\n",
      num(v.x(head_centre)), num(v.y(head_centre)), num(kPixelsPerMetre * head.radius_m));
  for (const models::ExternalWrench& w : loads) {
    const double force_n = w.force_world_n.norm();
    if (!(force_n > 0.0)) continue;
    const models::FramePose& frame = poses[w.point.frame];
    const Eigen::Vector3d at = frame.origin_m + frame.rotation * w.point.position;
    const double length_m = std::min(kMaxArrowMetres, kArrowMetresPerNewton * force_n);
    const Eigen::Vector3d tip = at + w.force_world_n / force_n * length_m;
    const double x0 = v.x(at), y0 = v.y(at), x1 = v.x(tip), y1 = v.y(tip);
    const double dx = x1 - x0, dy = y1 - y0, len = std::hypot(dx, dy);
    // A load along the line of sight shows as a dot, its head would have no direction.
    if (len < 2.0) {
      out += fmt::format("<circle class=\"load\" cx=\"{}\" cy=\"{}\" r=\"4\" fill=\"black\"/>\n", num(x0),
                         num(y0));
      continue;
    }
    const double ux = dx / len, uy = dy / len;
    out += fmt::format(
        "<path class=\"load\" d=\"M{} {}L{} {}M{} {}L{} {}L{} {}Z\" stroke=\"black\" stroke-width=\"2\" "
        "fill=\"black\"/>\n",
        num(x0), num(y0), num(x1), num(y1), num(x1), num(y1), num(x1 - 9 * ux + 4 * uy),
        num(y1 - 9 * uy - 4 * ux), num(x1 - 9 * ux - 4 * uy), num(y1 - 9 * uy + 4 * ux));
    out += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"12\">{:.1f} N</text>\n", num(x1 + 6), num(y1 + 4),
                       force_n);
  }
}

}  // namespace

std::vector<SegmentLine> segment_lines(const models::BodyModel& body, const studies::TaskState& state) {
  const models::FramePoses reference = models::forward_kinematics(body, body.reference_q());
  const models::FramePoses posed = models::forward_kinematics(body, state.q());
  const double stature_m = body.anthropometry().stature_m;
  std::vector<SegmentLine> lines;
  for (std::size_t i = 0; i < models::kSegmentCount; ++i) {
    const models::SegmentSpec& spec = models::segment_table()[i];
    const int attached = body.segments()[i].joint;
    // The axis at the reference posture (segment_table.hpp), carried rigidly with the attached frame.
    const Eigen::Vector3d axis(spec.direction[0], spec.direction[1], spec.direction[2]);
    const Eigen::Vector3d start_ref =
        reference[models::joint_index(spec.from_joint)].origin_m + axis * spec.start_per_h * stature_m;
    const Eigen::Vector3d end_ref = start_ref + axis * spec.length_per_h * stature_m;
    const auto carry = [&](const Eigen::Vector3d& p) {
      return posed[attached].origin_m + posed[attached].rotation * reference[attached].rotation.transpose() *
                                            (p - reference[attached].origin_m);
    };
    lines.push_back({carry(start_ref), carry(end_ref)});
  }
  return lines;
}

std::vector<SegmentLine> girdle_lines(const models::BodyModel& body, const studies::TaskState& state) {
  const std::vector<SegmentLine> lines = segment_lines(body, state);
  const auto index = [](std::string_view name) {
    std::size_t i = 0;
    while (models::segment_table()[i].name != name) ++i;
    return i;
  };
  const Eigen::Vector3d shoulder_line = lines[index("thorax")].end_m;
  const Eigen::Vector3d hip_line = lines[index("pelvis")].start_m;
  return {{shoulder_line, lines[index("right_upper_arm")].start_m},
          {shoulder_line, lines[index("left_upper_arm")].start_m},
          {hip_line, lines[index("right_thigh")].start_m},
          {hip_line, lines[index("left_thigh")].start_m}};
}

std::string stick_figure_svg(const std::string& id, const models::BodyModel& body,
                             const studies::TaskState& state) {
  const std::vector<SegmentLine> lines = segment_lines(body, state);
  const std::vector<SegmentLine> girdles = girdle_lines(body, state);
  const models::FramePoses poses = models::forward_kinematics(body, state.q());
  const std::vector<models::ExternalWrench> loads = models::resolve_loads(body, state.loads);
  double floor_z = 0.0;
  double top_z = 0.0;
  for (const SegmentLine& s : lines) {
    floor_z = std::min({floor_z, s.start_m.z(), s.end_m.z()});
    top_z = std::max({top_z, s.start_m.z(), s.end_m.z()});
  }
  const double height = std::max(kMinViewHeight, 30 + kPixelsPerMetre * (top_z - floor_z) + kHeadroom);
  std::string out = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" id=\"{}\" class=\"plot posture\" viewBox=\"0 0 {} {}\" "
      "width=\"{}\" height=\"{}\" font-family=\"DejaVu Sans, Arial, sans-serif\" role=\"img\" "
      "aria-label=\"posture, front and side view\">\n<rect width=\"{}\" height=\"{}\" fill=\"white\"/>\n",
      html_escape(id), 2 * kViewWidth, height, 2 * kViewWidth, height, 2 * kViewWidth, height);
  draw_view(out, View{0.0, false, floor_z, height}, "front (worker's left on the right)", lines, girdles,
            loads, poses, body);
  draw_view(out, View{kViewWidth, true, floor_z, height}, "side (from the right, forward to the right)",
            lines, girdles, loads, poses, body);
  out += fmt::format(
      "<text x=\"10\" y=\"{}\" font-size=\"11\">{:.3f} m, {:.1f} kg; arrows: external loads, {:g} m per 100 "
      "N</text>\n",
      num(height - 8), body.anthropometry().stature_m, body.anthropometry().mass_kg,
      100 * kArrowMetresPerNewton);
  return out + "</svg>\n";
}

}  // namespace ergopop::reports
