# recovery_rate_per_min only acts on an ma_recovery joint.
name: bad_input_case
task:
  duration_s: 180
  reporting_interval_s: 30
  state:
    posture_deg: {right_shoulder_flexion: 30}
population:
  reference_body: {stature_m: 1.759, mass_kg: 78.9}
  male: {stature_m: 1.759, mass_kg: 78.9}
joints:
  - label: shoulder
    joint: right_shoulder_flexion
    muscle_group: shoulder
    strength: {model: calibrated, action: shoulder_flexion, relative_load_at_mean: 0.3047, cv: 0.2311}
    recovery_rate_per_min: 3
workers: 2000
seed: 1
