  # bvh_unit given with a CSV clip: refused (it was ignored silently).
name: t
task:
  reporting_interval_s: 10
  phases:
    - motion: {file: ../../../studies/clips/box_lift.csv, bvh_unit: m}
population:
  reference_body: {stature_m: 1.759, mass_kg: 78.9}
  male: {stature_m: 1.759, mass_kg: 78.9}
joints:
  - label: shoulder
    joint: right_shoulder_flexion
    muscle_group: shoulder
    strength: {model: calibrated, action: shoulder_flexion, relative_load_at_mean: 0.3, cv: 0.2}
workers: 10
seed: 1
