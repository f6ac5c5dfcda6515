# A task of phases derives its length: duration_s beside phases is refused at its line.
name: t
task:
  duration_s: 60
  reporting_interval_s: 10
  phases:
    - rest: {duration_s: 10}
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
