# The 3CC over a task of phases has parameters per region only: muscle group general is refused, naming the
# joint's line, as on the held route.
name: t
task:
  reporting_interval_s: 10
  phases:
    - hold: {duration_s: 20, state: {posture_deg: {right_shoulder_flexion: 60}}}
population:
  reference_body: {stature_m: 1.759, mass_kg: 78.9}
  male: {stature_m: 1.759, mass_kg: 78.9}
joints:
  - label: shoulder
    joint: right_shoulder_flexion
    muscle_group: general
    strength: {model: calibrated, action: shoulder_flexion, relative_load_at_mean: 0.3, cv: 0.2}
    fatigue_model: three_compartment
workers: 10
seed: 1
