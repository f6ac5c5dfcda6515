# Right elbow at 45 deg of flexion (Harbo 2012 tested elbow flexion at 90 deg), at rest, no loads.
posture_deg: {right_elbow_flexion: 45}
