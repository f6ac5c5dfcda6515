# The paper's EADS drilling case (studies/drilling.yaml) with a published elbow strength: the same posture,
# loads, body, fatigue resistances and seed; the elbow's flexion strength comes from Harbo, Brincks &
# Andersen 2012 (isometric, measured at 90 deg, the drilling posture's elbow angle; models/
# harbo_2012_strength.hpp) for a workforce of 20 to 65 years, instead of the calibration to the paper's MET
# table. The shoulder stays calibrated: no readable source gives a population shoulder-flexion strength
# (Harbo 2012 has shoulder abduction and adduction only; Chaffin, Andersson & Martin 1999 is unconfirmed).
# docs/strength.md, "The drilling study both ways", sets the two runs side by side.
name: drilling_published
description: >-
  EADS fuselage drilling (Ma et al.) with Harbo 2012's published elbow-flexion strength for men aged
  20-65 years; shoulder calibrated as in the paper (no published shoulder-flexion source); 5 kg drill,
  shoulder flexion 30 deg, elbow flexion 90 deg, held for 180 s.
task:
  duration_s: 180
  reporting_interval_s: 30
  state:
    posture_deg:
      right_shoulder_flexion: 30
      right_elbow_flexion: 90
      left_shoulder_flexion: 30
      left_elbow_flexion: 90
    loads:
      - point: right_hand
        force_n: [0, 0, -24.525]
      - point: left_hand
        force_n: [0, 0, -24.525]
population:
  female_fraction: 0
  reference_body: {stature_m: 1.759, mass_kg: 78.9}
  male: {stature_m: 1.759, mass_kg: 78.9}
  # A workforce of 20 to 65 years, uniform (an assumption for illustration).
  age_years: {male: {min: 20, max: 65}}
joints:
  - label: shoulder
    joint: right_shoulder_flexion
    muscle_group: shoulder
    strength: {model: calibrated, action: shoulder_flexion, relative_load_at_mean: 0.3047, cv: 0.2311}
  - label: elbow
    joint: right_elbow_flexion
    muscle_group: elbow
    strength: {model: harbo_2012, action: elbow_flexion}
grid:
  strength_sigmas: [-2, -1, 0, 1, 2]
  met_resistance_sigmas: [-1, 0, 1]
  reduction_resistance_sigmas: [0, 1, 2]
workers: 1000000
seed: 20100628
