# A 2 m wide, 6 m long corridor closed by a wall 2 m ahead of the start pose (used by the system tests).
asu_scene_version: 1
name: corridor
source: test/scenes/corridor.yaml
seed: 0
wall_height_m: 2.6
floor_area_m2: 12
start_pose: {x_m: 0.0, y_m: 0.0, yaw_rad: 0.0}
rooms:
  - {name: corridor, min_m: [-3.0, -1.0], max_m: [3.0, 1.0]}
objects:
  - instance_id: 1
    class: floor
    name: floor_1
    parts:
      - {shape: box, position_m: [0, 0, -0.025], rotation_xyzw: [0, 0, 0, 1], size_m: [6, 2, 0.05], rgb: [150, 140, 120]}
  - instance_id: 2
    class: wall
    name: end_wall
    parts:
      - {shape: box, position_m: [2.05, 0, 1.3], rotation_xyzw: [0, 0, 0, 1], size_m: [0.1, 2, 2.6], rgb: [220, 220, 210]}
  - instance_id: 3
    class: wall
    name: side_walls
    parts:
      - {shape: box, position_m: [0, 1.05, 1.3], rotation_xyzw: [0, 0, 0, 1], size_m: [6, 0.1, 2.6], rgb: [200, 210, 220]}
      - {shape: box, position_m: [0, -1.05, 1.3], rotation_xyzw: [0, 0, 0, 1], size_m: [6, 0.1, 2.6], rgb: [200, 210, 220]}
  - instance_id: 4
    class: chair
    name: chair_4
    parts:
      - {shape: box, position_m: [-2.0, 0.5, 0.45], rotation_xyzw: [0, 0, 0, 1], size_m: [0.45, 0.45, 0.05], rgb: [120, 60, 30]}
      - {shape: box, position_m: [-2.2, 0.5, 0.7], rotation_xyzw: [0, 0, 0, 1], size_m: [0.05, 0.45, 0.5], rgb: [120, 60, 30]}
