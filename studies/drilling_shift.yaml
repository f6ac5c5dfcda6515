# The paper's EADS drilling job as it is worked (Ma et al.: "it takes 30 seconds to finish a hole", up to
# 2,000 holes around a fuselage junction): hold the drilling posture for 30 s per hole (studies/drilling.yaml's
# posture and drill), then carry the drill 5 s to the next hole (studies/clips/drilling_move.csv), hole after
# hole for an 8 h shift; the paper's calibrated strengths, Ma et al. 2010's recovery (it only acts when the
# arm is unloaded, and the drill is never put down here: the work-rest answer says how much rest per hole
# is needed).
name: drilling_shift
description: >-
  EADS fuselage drilling (Ma et al.) over a shift: 30 s per hole in the paper's posture, 5 s carrying the
  drill to the next hole, for 8 h; the paper's strength and fatigue-resistance percentiles.
task:
  phases:
    - hold:
        duration_s: 30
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
    - motion: {file: clips/drilling_move.csv}
  cycle: {shift_s: 28800}
  reporting_interval_s: 1800
  # The work-rest answer: the rest per hole (after the move) that lets 90 % of the workers end the shift
  # not exhausted and with at least 70 % of their strength. 95 % cannot be reached with any rest: more
  # than 5 % of the paper's population cannot hold one 30 s hole (the paper's MET table: 5th percentile
  # below 30 s).
  work_rest_target: {population_share: 0.90, strength_fraction: 0.70}
population:
  female_fraction: 0
  reference_body: {stature_m: 1.759, mass_kg: 78.9}
  male: {stature_m: 1.759, mass_kg: 78.9}
joints:
  # The paper's strengths (studies/drilling.yaml: 0.3047 and 0.0984 at the drilling posture's 19.0483 and
  # 10.3520 N.m). A calibrated strength of a task of phases is anchored on the cycle's peak torque at the
  # reference body (studies/SCHEMA.md), here in the move, 19.0719 and 10.3591 N.m (ergopop torques
  # studies/clips/drilling_move.csv): 0.3047 x 19.0719 / 19.0483 = 0.30508 and 0.0984 x 10.3591 / 10.3520
  # = 0.098468 give the same mean strengths, 62.52 and 105.20 N.m.
  - label: shoulder
    joint: right_shoulder_flexion
    muscle_group: shoulder
    strength: {model: calibrated, action: shoulder_flexion, relative_load_at_mean: 0.30508, cv: 0.2311}
    fatigue_model: ma_recovery
  - label: elbow
    joint: right_elbow_flexion
    muscle_group: elbow
    strength: {model: calibrated, action: elbow_flexion, relative_load_at_mean: 0.098468, cv: 0.2458}
    fatigue_model: ma_recovery
workers: 100000
seed: 20100628
