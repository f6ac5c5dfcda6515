# A motion phase's load window that ends after the clip (the clip lasts 14 s).
name: t
task:
  phases:
    - motion:
        file: ../../../studies/clips/assembly_cycle.csv
        loads:
          - {from_s: 3, to_s: 20, loads: [{point: right_hand, force_n: [0, 0, -24.525]}]}
  reporting_interval_s: 7
population:
  reference_body: {stature_m: 1.759, mass_kg: 78.9}
  male: {stature_m: 1.759, mass_kg: 78.9}
joints:
  - label: shoulder
    joint: right_shoulder_flexion
    muscle_group: shoulder
    strength: {model: calibrated, action: shoulder_flexion, relative_load_at_mean: 0.3, cv: 0.2}
workers: 1000
seed: 7
