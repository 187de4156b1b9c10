# A hand-made 4 m x 3 m room with one table and one cabinet (asu_bench's tests): small enough
# that a run of 30 simulated seconds observes most of it.
asu_scene_version: 1
name: tiny_room
source: src/asu_bench/test/scenes/tiny_room.yaml
seed: 0
wall_height_m: 2.6
floor_area_m2: 12
start_pose: {x_m: -0.8, y_m: 0.0, yaw_rad: 0.0}
rooms:
  - {name: room, min_m: [-2.0, -1.5], max_m: [2.0, 1.5]}
objects:
  - instance_id: 1
    class: floor
    name: floor_1
    parts:
      - {shape: box, position_m: [0, 0, -0.025], rotation_xyzw: [0, 0, 0, 1], size_m: [4.2, 3.2, 0.05], rgb: [150, 140, 120]}
  - instance_id: 2
    class: wall
    name: walls_x
    parts:
      - {shape: box, position_m: [2.05, 0, 1.3], rotation_xyzw: [0, 0, 0, 1], size_m: [0.1, 3.2, 2.6], rgb: [220, 220, 210]}
      - {shape: box, position_m: [-2.05, 0, 1.3], rotation_xyzw: [0, 0, 0, 1], size_m: [0.1, 3.2, 2.6], rgb: [220, 220, 210]}
  - instance_id: 3
    class: wall
    name: walls_y
    parts:
      - {shape: box, position_m: [0, 1.55, 1.3], rotation_xyzw: [0, 0, 0, 1], size_m: [4.2, 0.1, 2.6], rgb: [200, 210, 220]}
      - {shape: box, position_m: [0, -1.55, 1.3], rotation_xyzw: [0, 0, 0, 1], size_m: [4.2, 0.1, 2.6], rgb: [200, 210, 220]}
  - instance_id: 4
    class: table
    name: table_4
    parts:
      - {shape: box, position_m: [1.2, 0.6, 0.72], rotation_xyzw: [0, 0, 0, 1], size_m: [1.0, 0.6, 0.04], rgb: [140, 90, 50]}
      - {shape: box, position_m: [0.75, 0.35, 0.35], rotation_xyzw: [0, 0, 0, 1], size_m: [0.05, 0.05, 0.7], rgb: [140, 90, 50]}
      - {shape: box, position_m: [1.65, 0.35, 0.35], rotation_xyzw: [0, 0, 0, 1], size_m: [0.05, 0.05, 0.7], rgb: [140, 90, 50]}
      - {shape: box, position_m: [0.75, 0.85, 0.35], rotation_xyzw: [0, 0, 0, 1], size_m: [0.05, 0.05, 0.7], rgb: [140, 90, 50]}
      - {shape: box, position_m: [1.65, 0.85, 0.35], rotation_xyzw: [0, 0, 0, 1], size_m: [0.05, 0.05, 0.7], rgb: [140, 90, 50]}
  - instance_id: 5
    class: cabinet
    name: cabinet_5
    parts:
      - {shape: box, position_m: [1.2, -1.2, 0.5], rotation_xyzw: [0, 0, 0, 1], size_m: [1.2, 0.5, 1.0], rgb: [90, 70, 60]}
