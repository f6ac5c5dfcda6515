# Regression case: the drilling hold (studies/drilling.yaml) with Xia & Frey-Law's three-compartment
# model on both joints instead of Ma's, so the CVODE table path of `ergopop run` is pinned down.
# Its numbers are not a study of anything; only their bytes matter.
name: regression_three_compartment
description: Drilling hold with the three-compartment fatigue model on the shoulder and elbow.
task:
  duration_s: 180
  reporting_interval_s: 30
  state:
    posture_deg: {right_shoulder_flexion: 30, right_elbow_flexion: 90, left_shoulder_flexion: 30,
                  left_elbow_flexion: 90}
    loads:
      - {point: right_hand, force_n: [0, 0, -24.525]}
      - {point: left_hand, force_n: [0, 0, -24.525]}
population:
  female_fraction: 0
  reference_body: {stature_m: 1.759, mass_kg: 78.9}
  male: {stature_m: 1.759, mass_kg: 78.9}
joints:
  - label: shoulder
    joint: right_shoulder_flexion
    muscle_group: shoulder
    strength: {model: calibrated, action: shoulder_flexion, relative_load_at_mean: 0.3047, cv: 0.2311}
    fatigue_model: three_compartment
  - label: elbow
    joint: right_elbow_flexion
    muscle_group: elbow
    strength: {model: calibrated, action: elbow_flexion, relative_load_at_mean: 0.0984, cv: 0.2458}
    fatigue_model: three_compartment
grid:
  strength_sigmas: [-2, -1, 0, 1, 2]
  met_resistance_sigmas: [-1, 0, 1]
  reduction_resistance_sigmas: [0, 1, 2]
workers: 20000
seed: 20100628
