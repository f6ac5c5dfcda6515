# harbo_2012_angle must be reported at an elbow flexion joint, whose angle its shape is read at.
name: bad_input_case
task:
  duration_s: 180
  reporting_interval_s: 30
  state:
    posture_deg: {right_elbow_flexion: 45}
    loads:
      - {point: right_hand, force_n: [0, 0, 24.525]}
population:
  female_fraction: 0
  reference_body: {stature_m: 1.759, mass_kg: 78.9}
  male: {stature_m: 1.759, mass_kg: 78.9}
  age_years: {male: {min: 20, max: 65}}
joints:
  - label: elbow
    joint: right_shoulder_flexion
    muscle_group: elbow
    strength: {model: harbo_2012_angle, action: elbow_flexion}
workers: 2000
seed: 1
