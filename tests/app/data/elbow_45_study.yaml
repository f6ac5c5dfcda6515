# Elbow flexion held at 45 deg (Harbo 2012 tested it at 90 deg), 2 kg in the right hand, harbo_2012_angle.
name: elbow_45
description: Right elbow flexed 45 deg holding 2 kg, for the harbo_2012_angle composite strength.
task:
  duration_s: 180
  reporting_interval_s: 30
  state:
    posture_deg: {right_shoulder_flexion: 30, right_elbow_flexion: 45}
    loads:
      - {point: right_hand, force_n: [0, 0, -19.62]}
population:
  female_fraction: 0.5
  reference_body: {stature_m: 1.759, mass_kg: 78.9}
  male: {stature_m: 1.759, mass_kg: 78.9}
  female: {stature_m: 1.62, mass_kg: 62}
  age_years: {male: {min: 20, max: 65}, female: {min: 20, max: 65}}
joints:
  - label: elbow
    joint: right_elbow_flexion
    muscle_group: elbow
    strength: {model: harbo_2012_angle, action: elbow_flexion}
workers: 20000
seed: 11
