# A 7 m x 7 m room with a table, a chair, a sofa and a bookshelf along the walls, and the robot in
# the middle: from a camera 1 m above the floor the open floor shows from 2.2 m on, so most map
# voxels below 0.08 m are floor (the semantic pipeline rostest checks their labels). Colours from
# the house generator's palettes.
asu_scene_version: 1
name: one_room
source: src/asu_semantic/test/ros/one_room.yaml
seed: 0
wall_height_m: 2.6
floor_area_m2: 49
start_pose: {x_m: 0.0, y_m: 0.0, yaw_rad: 0.0}
rooms:
  - {name: room, min_m: [-3.5, -3.5], max_m: [3.5, 3.5]}
objects:
  - instance_id: 1
    class: floor
    name: floor_1
    parts:
      - {shape: box, position_m: [0, 0, -0.025], rotation_xyzw: [0, 0, 0, 1], size_m: [7.2, 7.2, 0.05], rgb: [193, 154, 107]}
  - instance_id: 2
    class: ceiling
    name: ceiling_2
    parts:
      - {shape: box, position_m: [0, 0, 2.625], rotation_xyzw: [0, 0, 0, 1], size_m: [7.2, 7.2, 0.05], rgb: [245, 245, 242]}
  - instance_id: 3
    class: wall
    name: walls_3
    parts:
      - {shape: box, position_m: [3.55, 0, 1.3], rotation_xyzw: [0, 0, 0, 1], size_m: [0.1, 7.2, 2.6], rgb: [235, 232, 225]}
      - {shape: box, position_m: [-3.55, 0, 1.3], rotation_xyzw: [0, 0, 0, 1], size_m: [0.1, 7.2, 2.6], rgb: [235, 232, 225]}
      - {shape: box, position_m: [0, 3.55, 1.3], rotation_xyzw: [0, 0, 0, 1], size_m: [7.0, 0.1, 2.6], rgb: [235, 232, 225]}
      - {shape: box, position_m: [0, -3.55, 1.3], rotation_xyzw: [0, 0, 0, 1], size_m: [7.0, 0.1, 2.6], rgb: [235, 232, 225]}
  - instance_id: 4
    class: table
    name: table_4
    parts:
      - {shape: box, position_m: [2.8, 1.5, 0.73], rotation_xyzw: [0, 0, 0, 1], size_m: [0.8, 1.2, 0.04], rgb: [150, 111, 51]}
      - {shape: box, position_m: [2.45, 0.95, 0.355], rotation_xyzw: [0, 0, 0, 1], size_m: [0.05, 0.05, 0.71], rgb: [150, 111, 51]}
      - {shape: box, position_m: [3.15, 0.95, 0.355], rotation_xyzw: [0, 0, 0, 1], size_m: [0.05, 0.05, 0.71], rgb: [150, 111, 51]}
      - {shape: box, position_m: [2.45, 2.05, 0.355], rotation_xyzw: [0, 0, 0, 1], size_m: [0.05, 0.05, 0.71], rgb: [150, 111, 51]}
      - {shape: box, position_m: [3.15, 2.05, 0.355], rotation_xyzw: [0, 0, 0, 1], size_m: [0.05, 0.05, 0.71], rgb: [150, 111, 51]}
  - instance_id: 5
    class: chair
    name: chair_5
    parts:
      - {shape: box, position_m: [2.1, 1.5, 0.45], rotation_xyzw: [0, 0, 0, 1], size_m: [0.45, 0.45, 0.05], rgb: [120, 81, 45]}
      - {shape: box, position_m: [1.9, 1.5, 0.7], rotation_xyzw: [0, 0, 0, 1], size_m: [0.05, 0.45, 0.5], rgb: [120, 81, 45]}
      - {shape: box, position_m: [1.9, 1.3, 0.21], rotation_xyzw: [0, 0, 0, 1], size_m: [0.04, 0.04, 0.42], rgb: [120, 81, 45]}
      - {shape: box, position_m: [1.9, 1.7, 0.21], rotation_xyzw: [0, 0, 0, 1], size_m: [0.04, 0.04, 0.42], rgb: [120, 81, 45]}
      - {shape: box, position_m: [2.3, 1.3, 0.21], rotation_xyzw: [0, 0, 0, 1], size_m: [0.04, 0.04, 0.42], rgb: [120, 81, 45]}
      - {shape: box, position_m: [2.3, 1.7, 0.21], rotation_xyzw: [0, 0, 0, 1], size_m: [0.04, 0.04, 0.42], rgb: [120, 81, 45]}
  - instance_id: 6
    class: sofa
    name: sofa_6
    parts:
      - {shape: box, position_m: [-1.0, 3.0, 0.22], rotation_xyzw: [0, 0, 0, 1], size_m: [2.0, 0.9, 0.44], rgb: [90, 110, 140]}
      - {shape: box, position_m: [-1.0, 3.35, 0.7], rotation_xyzw: [0, 0, 0, 1], size_m: [2.0, 0.2, 0.52], rgb: [90, 110, 140]}
  - instance_id: 7
    class: bookshelf
    name: bookshelf_7
    parts:
      - {shape: box, position_m: [-2.5, -3.3, 0.9], rotation_xyzw: [0, 0, 0, 1], size_m: [1.0, 0.3, 1.8], rgb: [101, 67, 33]}
