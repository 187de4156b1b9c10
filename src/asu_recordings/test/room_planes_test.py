#!/usr/bin/python3
"""Tests of scripts/room_planes.py (the report's floor and wall figures) on synthetic voxel rooms.

The room (5 m x 4 m, 2.5 m high, 5 cm voxels): floor, ceiling, four walls, a cabinet against the
west wall (1.2 m wide, 0.9 m high: the wall behind it is hidden), a free-standing cabinet
(1.6 m wide, 1.8 m high, 0.6 m deep) and a table on four legs. Labels are known: a 0.5 m x 0.5 m
patch of floor is labelled other_furniture, a 1 m x 1 m patch of the east wall cabinet. The room
is built from surfaces sampled every 1 cm, moved (yaw, shift) and turned into voxels; with no
yaw its surfaces lie on voxel centres, so the figures can be counted by hand.
"""
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "scripts"))
import room_planes  # noqa: E402

V = 0.05
WALL, FLOOR, CEILING, TABLE, CABINET, OTHER = 1, 2, 3, 8, 10, 16
NAMES = {0: "unlabeled", WALL: "wall", FLOOR: "floor", CEILING: "ceiling", TABLE: "table",
         CABINET: "cabinet", OTHER: "other_furniture"}
FITTED = {"map_source": "floor fit", "floor_found": True, "floor_message": "floor found: test"}
FALLBACK = {"map_source": "fallback (no floor): cameras' up along +z, z = 0 at the lowest surface seen",
            "floor_found": False, "floor_message": "no floor: test"}
STEP = 0.01


def rect(origin, e1, e2, len1, len2, exclude=None):
    """Samples of the rectangle origin + a e1 + b e2, a in [0, len1), b in [0, len2)."""
    a = (np.arange(int(round(len1 / STEP))) + 0.5) * STEP
    b = (np.arange(int(round(len2 / STEP))) + 0.5) * STEP
    A, B = np.meshgrid(a, b, indexing="ij")
    p = (np.asarray(origin, float)[None, :] + A.reshape(-1, 1) * np.asarray(e1, float)
         + B.reshape(-1, 1) * np.asarray(e2, float))
    if exclude is not None:
        p = p[~exclude(p)]
    return p


X, Y, Z = (1, 0, 0), (0, 1, 0), (0, 0, 1)
C = V / 2  # surfaces on voxel centres


def box_faces(x0, x1, y0, y1, h, back=True):
    """The sides (the one at x0 only with back) and the top of a box standing on the floor, on
    voxel centres inside it."""
    faces = [rect((x1 - C, y0, 0), Y, Z, y1 - y0, h),
             rect((x0, y0 + C, 0), X, Z, x1 - x0, h), rect((x0, y1 - C, 0), X, Z, x1 - x0, h),
             rect((x0, y0, h - C), X, Y, x1 - x0, y1 - y0)]
    return faces + ([rect((x0 + C, y0, 0), Y, Z, y1 - y0, h)] if back else [])


def in_box(p, x0, x1, y0, y1):
    return (p[:, 0] >= x0) & (p[:, 0] < x1) & (p[:, 1] >= y0) & (p[:, 1] < y1)


CAB_A = (0.0, 0.6, 1.0, 2.2)     # against the west wall, 0.9 m high
CAB_B = (2.5, 3.1, 1.5, 3.1)     # free-standing, 1.8 m high
LEGS = [(3.52, 0.52), (4.47, 0.52), (3.52, 1.27), (4.47, 1.27)]  # one voxel column each


def room(yaw_deg=0.0, shift=(0.0, 0.0), walls=True):
    """(xyz of voxel centres, class per voxel) of the room, yawed about its centre and shifted."""
    parts = []  # (samples, label), the first label given to a voxel wins
    parts.append((rect((5.0 + C, 1.0, 0.5), Y, Z, 1.0, 1.0), CABINET))  # mislabelled wall patch
    if walls:
        hidden_a = lambda p: (p[:, 1] >= CAB_A[2]) & (p[:, 1] < CAB_A[3]) & (p[:, 2] < 0.9)
        parts += [(rect((-C, 0, 0), Y, Z, 4.0, 2.5, hidden_a), WALL),
                  (rect((5.0 + C, 0, 0), Y, Z, 4.0, 2.5), WALL),
                  (rect((0, -C, 0), X, Z, 5.0, 2.5), WALL),
                  (rect((0, 4.0 + C, 0), X, Z, 5.0, 2.5), WALL)]
    parts += [(f, CABINET) for f in box_faces(*CAB_A, 0.9, back=False) + box_faces(*CAB_B, 1.8)]
    parts += [(rect((3.5, 0.5, 0.75 - C), X, Y, 1.0, 0.8), TABLE)]
    parts += [(rect((x, y, 0), Z, X, 0.75, STEP), TABLE) for x, y in LEGS]
    parts.append((rect((1.0, 2.5, C), X, Y, 0.5, 0.5), OTHER))  # mislabelled floor patch
    under = lambda p: in_box(p, *CAB_A) | in_box(p, *CAB_B)
    parts.append((rect((0, 0, C), X, Y, 5.0, 4.0, under), FLOOR))
    parts.append((rect((0, 0, 2.5 + C), X, Y, 5.0, 4.0), CEILING))
    pts = np.concatenate([p for p, _ in parts])
    labels = np.concatenate([np.full(len(p), c) for p, c in parts])
    yaw = np.deg2rad(yaw_deg)
    R = np.array([[np.cos(yaw), -np.sin(yaw)], [np.sin(yaw), np.cos(yaw)]])
    centre = np.array([2.5, 2.0])
    pts[:, :2] = (pts[:, :2] - centre) @ R.T + centre + np.asarray(shift)
    ijk = np.floor(pts / V).astype(np.int64)
    _, first = np.unique(ijk, axis=0, return_index=True)
    return (ijk[first] + 0.5) * V, labels[first]


class RoomPlanesTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.xyz, cls.cls = room()
        cls.fig = room_planes.room_figures(cls.xyz, cls.cls, NAMES, FITTED)

    def test_floor_figure_exact(self):
        # Every floor column but those under the two cabinets and the four legs (whose foot is
        # the leg's voxel, stacked, so not horizontal); the feet of walls and cabinets stack too.
        floor = 100 * 80 - 12 * 24 - 12 * 32 - 4
        self.assertEqual(self.fig["floor_plane_voxels"], floor)
        self.assertEqual(self.fig["floor_plane_labelled_floor"], (floor - 100) / floor)
        self.assertIn("fitted", self.fig["floor_source"])

    def test_wall_figure_exact(self):
        # All wall voxels (the west wall behind cabinet A hidden) but their feet beside the floor
        # (junctions: 56 + 80 + 100 + 100 columns), and the voxels of cabinet A's two sides that
        # touch the west wall (one voxel from its plane, stacked), their feet and tops excepted
        # (junctions with the floor and with the cabinet's top).
        walls = 2 * 100 * 50 + 80 * 50 + (80 * 50 - 24 * 18) - (56 + 80 + 100 + 100)
        self.assertEqual(self.fig["wall_plane_voxels"], walls + 32)
        self.assertEqual(self.fig["wall_planes_labelled_wall"], (walls - 400) / (walls + 32))
        planes = self.fig["wall_planes"]
        self.assertEqual(len(planes), 4, planes)
        self.assertEqual(sum(p["voxels"] for p in planes), walls + 32)
        # Normals into the room; offsets n.p of the wall voxels' centres (the voxels one voxel
        # off a wall, cabinet A's sides and the neighbouring walls' ends, pull a fit by < 2 mm).
        for ex, ey, ed in ((1.0, 0.0, -0.025), (-1.0, 0.0, -5.025), (0.0, 1.0, -0.025),
                           (0.0, -1.0, -4.025)):
            match = [p for p in planes if p["normal"][0] * ex + p["normal"][1] * ey > 0.9999]
            self.assertEqual(len(match), 1, planes)
            self.assertAlmostEqual(match[0]["offset_m"], ed, delta=0.002)
            self.assertEqual(match[0]["behind_share"], 0.0)
            self.assertAlmostEqual(match[0]["height_m"], 2.45)  # the foot is a junction

    def test_free_standing_cabinet_is_no_wall(self):
        # Its front (x = 2.525 m, 1.6 m x 1.8 m) is large enough, but the room behind it is seen.
        fronts = [p for p in self.fig["vertical_planes_not_bounding"]
                  if abs(abs(p["normal"][0]) - 1) < 1e-3 and abs(abs(p["offset_m"]) - 2.525) < 0.01]
        self.assertEqual(len(fronts), 1, self.fig["vertical_planes_not_bounding"])
        self.assertFalse(fronts[0]["bounding"])
        self.assertGreater(fronts[0]["behind_share"], 0.2)
        self.assertAlmostEqual(fronts[0]["area_m2"], 32 * 34 * V * V)  # foot and top rows: junctions
        for p in self.fig["wall_planes"]:
            self.assertFalse(abs(abs(p["offset_m"]) - 2.525) < 0.1 or abs(abs(p["offset_m"]) - 3.075) < 0.1)

    def test_rotated_room(self):
        xyz, cls = room(30.0, (0.37, -0.81))
        fig = room_planes.room_figures(xyz, cls, NAMES, FITTED)
        planes = fig["wall_planes"]
        self.assertEqual(len(planes), 4, planes)
        angles = sorted(np.degrees(np.arctan2(p["normal"][1], p["normal"][0])) % 360 for p in planes)
        for a, e in zip(angles, [30, 120, 210, 300]):
            self.assertAlmostEqual(a, e, delta=0.3)
        centre = np.array([2.5 + 0.37, 2.0 - 0.81])
        for p in planes:
            self.assertGreater(np.dot(p["normal"][:2], centre) - p["offset_m"], 1.9)  # into the room
            self.assertGreater(p["area_m2"], 8.0)
        # Floor: the voxels at the floor's height that are labelled floor or other_furniture,
        # less a few where a wall's or a cabinet's foot stacks on them.
        low = np.abs(xyz[:, 2] - C) < 1e-6
        floor, rug = int((low & (cls == FLOOR)).sum()), int((low & (cls == OTHER)).sum())
        self.assertLessEqual(fig["floor_plane_voxels"], floor + rug)
        self.assertGreater(fig["floor_plane_voxels"], 0.97 * (floor + rug))
        self.assertAlmostEqual(fig["floor_plane_labelled_floor"], floor / (floor + rug), delta=0.002)
        # Walls: every wall voxel but the feet beside the floor, and the mislabelled patch, on
        # the four planes, and a few of cabinet A's sides against the west wall; no ceiling voxel
        # (the staircase puts some on top of a wall's column: junctions).
        yaw = np.deg2rad(30.0)
        local = xyz[:, :2] - centre
        x_room = np.cos(yaw) * local[:, 0] + np.sin(yaw) * local[:, 1] + 2.5
        ijk = np.floor(xyz / V).astype(np.int64)
        walls = int(((cls == WALL) & (ijk[:, 2] > 0)).sum())
        patch = int(((cls == CABINET) & (np.abs(x_room - (5.0 + C)) < V)).sum())
        self.assertGreater(patch, 400)
        on_planes = fig["wall_plane_voxels"]
        labelled = fig["wall_planes_labelled_wall"] * on_planes
        self.assertGreaterEqual(labelled, walls - 1e-6)
        self.assertLess(labelled, walls + 0.01 * walls)
        self.assertGreaterEqual(on_planes, labelled + patch - 1e-6)
        self.assertLess(on_planes, labelled + patch + 100)

    def test_no_floor_no_floor_figure(self):
        for info in (FALLBACK, None, {"map_source": "identity (the recording's world)",
                                      "floor_found": False, "floor_message": ""}):
            fig = room_planes.room_figures(self.xyz, self.cls, NAMES, info)
            self.assertIsNone(fig["floor_plane_labelled_floor"])
            self.assertEqual(fig["floor_plane_voxels"], 0)
            self.assertNotIn("fitted", fig["floor_source"])
            self.assertEqual(fig["wall_planes_labelled_wall"], self.fig["wall_planes_labelled_wall"])
        self.assertIn("no floor found", room_planes.room_figures(
            self.xyz, self.cls, NAMES, FALLBACK)["floor_source"])
        given = room_planes.room_figures(self.xyz, self.cls, NAMES,
                                         {"map_source": "parameter ~T_map_world", "floor_found": False})
        self.assertEqual(given["floor_plane_labelled_floor"], self.fig["floor_plane_labelled_floor"])

    def test_no_walls_no_wall_figure(self):
        xyz, cls = room(walls=False)
        fig = room_planes.room_figures(xyz, cls, NAMES, FITTED)
        self.assertEqual(fig["wall_planes"], [])
        self.assertIsNone(fig["wall_planes_labelled_wall"])
        self.assertEqual(fig["wall_plane_voxels"], 0)

    def test_empty_and_settings(self):
        fig = room_planes.room_figures(np.zeros((0, 3)), np.zeros(0, int), NAMES, FITTED)
        self.assertIsNone(fig["floor_plane_labelled_floor"])
        self.assertIsNone(fig["wall_planes_labelled_wall"])
        with self.assertRaises(ValueError):
            room_planes.PlaneConfig(min_area_m2=0)
        with self.assertRaises(ValueError):
            room_planes.PlaneConfig(min_area=1.0)


if __name__ == "__main__":
    unittest.main()
