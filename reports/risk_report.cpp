#include "reports/risk_report.hpp"

#include <fmt/format.h>

#include <string>

#include <nlohmann/json.hpp>

namespace ergopop::reports {
namespace {

namespace back = models::low_back;

// The prose takes its figures from the constants of models/low_back_load.hpp, their one home.
std::string model_text() {
  return fmt::format(
      "single equivalent extensor muscle, moment arm {} m (Chaffin, Andersson & Martin, "
      "Occupational Biomechanics), on the net moment and force of the body's inverse dynamics "
      "at its lumbar joint",
      back::kExtensorMomentArmM);
}

std::string limits_text() {
  return fmt::format(
      "NIOSH Back Compression Design Limit {} N and Upper Limit {} N (NIOSH 1981 Work Practices "
      "Guide; Waters et al. 1993)",
      back::kCompressionDesignLimitN, back::kCompressionUpperLimitN);
}
constexpr std::string_view kNotes =
    "L5/S1 is the body model's lumbar joint (the pelvis-trunk junction of the paper's Table 1, at the pelvis "
    "origin). The abdominal-pressure term of the book's model is not applied (its coefficients could not be "
    "read), so compression is the model's upper estimate; lateral bending and twisting moments are not in "
    "the sagittal model. Shear > 0: the trunk pushes forward on the pelvis.";

std::string verdict(double compression_n) {
  if (compression_n > back::kCompressionUpperLimitN)
    return fmt::format("above the upper limit ({} N)", back::kCompressionUpperLimitN);
  if (compression_n > back::kCompressionDesignLimitN)
    return fmt::format("above the design limit ({} N)", back::kCompressionDesignLimitN);
  return fmt::format("below the design limit ({} N)", back::kCompressionDesignLimitN);
}

}  // namespace

std::string render_risk_table(const PostureRisk& r) {
  const models::Anthropometry& a = r.body.anthropometry();
  std::string out = fmt::format("# Low back at one posture: {:.3f} m, {:.1f} kg, supported by {}\n\n",
                                a.stature_m, a.mass_kg, models::to_string(r.support));
  out += fmt::format("{:<28} {:>10}\n", "quantity", "value");
  out += fmt::format("{:<28} {:>10.1f}\n", "extension_moment_nm", r.back.extension_moment_nm);
  out += fmt::format("{:<28} {:>10.1f}\n", "extensor_force_n", r.back.muscle_force_n);
  out += fmt::format("{:<28} {:>10.1f}\n", "l5s1_compression_n", r.back.compression_n);
  out += fmt::format("{:<28} {:>10.1f}\n", "l5s1_shear_n", r.back.shear_n);
  out +=
      fmt::format("\nCompression {:.0f} N: {}.\nModel: {}.\nLimits: {}.\nNotes: {}\n", r.back.compression_n,
                  verdict(r.back.compression_n), model_text(), limits_text(), kNotes);
  return out;
}

std::string render_risk_json(const PostureRisk& r) {
  const models::Anthropometry& a = r.body.anthropometry();
  nlohmann::ordered_json root;
  root["person"] = {{"stature_m", a.stature_m}, {"mass_kg", a.mass_kg}};
  root["support"] = std::string(models::to_string(r.support));
  root["level"] = "L5/S1";
  root["extension_moment_nm"] = r.back.extension_moment_nm;
  root["extensor_force_n"] = r.back.muscle_force_n;
  root["l5s1_compression_n"] = r.back.compression_n;
  root["l5s1_shear_n"] = r.back.shear_n;
  root["limits"] = {{"back_compression_design_limit_n", back::kCompressionDesignLimitN},
                    {"back_compression_upper_limit_n", back::kCompressionUpperLimitN}};
  root["above_design_limit"] = r.back.compression_n > back::kCompressionDesignLimitN;
  root["above_upper_limit"] = r.back.compression_n > back::kCompressionUpperLimitN;
  root["model"] = model_text();
  root["limits_source"] = limits_text();
  root["notes"] = std::string(kNotes);
  return root.dump(2) + "\n";
}

}  // namespace ergopop::reports
