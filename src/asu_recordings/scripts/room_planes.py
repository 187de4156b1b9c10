"""Room figures of a labelled surface that need no ground truth (issue #20), numpy only.

The input is what asu_save_labelled_surface writes: one point per labelled surface voxel (its
centre, in the map frame, z up) with a class id. Two figures, both shares of voxels that the
geometry alone picks, whatever their labels:

floor_plane_labelled_floor
    The share labelled floor of the floor-plane voxels: surface voxels whose centre lies within
    floor_band_m (5 cm, one voxel) of the map's z = 0 (the player's fitted floor) and whose local
    surface is horizontal. Horizontal is decided per column: the surface extraction gives one
    voxel where a surface crosses a column, so a horizontal surface is a voxel with no surface
    voxel directly above or below it, while a vertical surface (a wall, the front of a cabinet,
    a table leg) stacks voxels in its column. The foot of a wall or of a cabinet is thus no
    floor-plane voxel, the floor in front of it is.
    Only computed when the map's z = 0 is a floor (fitted, or given by ~T_map_world); after the
    player's fallback (z = 0 at the lowest surface seen) or without a map frame it is None.

wall_planes_labelled_wall
    The share labelled wall of the voxels on the room's bounding vertical planes. Planes are
    found without labels on the vertical-surface voxels (those that stack, see above; less the
    junctions: a stack's end voxel with a horizontal surface voxel beside it at its height, i.e.
    the edge of the floor or the ceiling where it meets the wall, or the wall's own foot): a Hough
    transform over vertical planes (normal horizontal, 1 deg steps, 5 cm offset bins, a peak is
    the vote of the voxels within inlier_distance_m = 1.5 voxels), refined by least squares on
    its inliers (still vertical), split along the plane where its inliers leave a gap wider than
    max_gap_m, one segment at a time. A segment is a wall plane when it is large (area of the
    5 cm cells it covers on the plane >= min_area_m2, width >= min_width_m, height >=
    min_height_m) and bounding: of the map's voxels (all classes, horizontal ones too) in its
    footprint band (whose position along the plane lies within the segment's width, at any
    height and any distance) that are not on the plane, at most max_behind_share lie on its
    far side. Its normal is turned towards the near side, into the room. The inliers of every
    plane tried leave the pool, so a voxel counts once (corners go to the plane found first).

What the bounding rule catches: the walls of a room mapped from inside, with furniture in front
of them (in front is the room's side); not the front of a cabinet standing in the room (the wall
or the floor and ceiling behind it are seen in its band), nor the front of a tall cabinet
against a wall whose upper part or the ceiling strip above the cabinet was seen behind it. In a
map of several rooms: the walls that bound the mapped area and the walls of a room whose far
side was not mapped within the wall's width; a partition wall mapped from both rooms has the
other room behind it and is listed as a large vertical plane that does not bound
(bounding false), outside the figure. An open doorway through which the next room was mapped
puts that room in the wall's band: a wall passes while it stays under max_behind_share.
"""
import numpy as np

_OFFSET = 1 << 20  # voxel indices within +-2^20 (52 km at 5 cm) pack into one int64 key


class PlaneConfig:
    """Thresholds of the room figures (units in the names)."""

    def __init__(self, **kw):
        self.voxel_m = 0.05
        self.floor_band_m = 0.05
        self.inlier_distance_m = 0.075
        self.angle_step_deg = 1.0
        self.max_gap_m = 0.3
        self.min_area_m2 = 1.5
        self.min_width_m = 1.0
        self.min_height_m = 1.0
        self.max_behind_share = 0.05
        self.max_planes = 40
        for k, v in kw.items():
            if not hasattr(self, k):
                raise ValueError("PlaneConfig: unknown setting %s" % k)
            setattr(self, k, v)
        self.validate()

    def validate(self):
        for name in ("voxel_m", "floor_band_m", "inlier_distance_m", "angle_step_deg", "max_gap_m",
                     "min_area_m2", "min_width_m", "min_height_m"):
            if not getattr(self, name) > 0:
                raise ValueError("PlaneConfig: %s must be > 0, is %r" % (name, getattr(self, name)))
        if not 0 <= self.max_behind_share < 0.5:
            raise ValueError("PlaneConfig: max_behind_share must be in [0, 0.5)")


def voxel_indices(xyz, voxel_m):
    return np.floor(np.asarray(xyz, dtype=float) / voxel_m).astype(np.int64)


def _keys(ijk):
    o = ijk + _OFFSET
    return (o[:, 0] << 42) | (o[:, 1] << 21) | o[:, 2]


def _lookup(ijk):
    """keys of ijk and a function telling which keys are among them."""
    keys = _keys(ijk)
    order = np.sort(keys)

    def present(k):
        if not len(order):
            return np.zeros(len(k), bool)
        pos = np.minimum(np.searchsorted(order, k), len(order) - 1)
        return order[pos] == k

    return keys, present


def vertical_mask(ijk):
    """True where the voxel's column holds a surface voxel directly above or below it."""
    keys, present = _lookup(ijk)
    return present(keys + 1) | present(keys - 1)


def junction_mask(ijk, vertical):
    """Vertical voxels at an end of their column's stack with a horizontal surface voxel beside
    them at the same height (one of the 8 around): where a wall meets the floor or the ceiling,
    the edge of the horizontal surface, left out of the wall planes."""
    keys, present = _lookup(ijk)
    above, below = present(keys + 1), present(keys - 1)
    _, horizontal = _lookup(ijk[~vertical])
    beside = np.zeros(len(ijk), bool)
    for dx in (-1, 0, 1):
        for dy in (-1, 0, 1):
            if dx or dy:
                beside |= horizontal(keys + (dx << 42) + (dy << 21))
    return vertical & ~(above & below) & beside


def floor_plane_mask(ijk, vertical, cfg):
    """Horizontal surface voxels whose centre lies within cfg.floor_band_m of z = 0."""
    z = (ijk[:, 2] + 0.5) * cfg.voxel_m
    return (np.abs(z) <= cfg.floor_band_m + 1e-9) & ~vertical


def _hough_peak(xy, weights, cfg):
    """(theta, offset, votes) of the best vertical plane n.p = d, n = (cos t, sin t)."""
    v = cfg.voxel_m
    thetas = np.deg2rad(np.arange(0.0, 180.0, cfg.angle_step_deg))
    d = np.cos(thetas)[:, None] * xy[None, :, 0] + np.sin(thetas)[:, None] * xy[None, :, 1]
    b = np.floor(d / v).astype(np.int64)
    bmin = int(b.min())
    nb = int(b.max()) - bmin + 3
    flat = (np.arange(len(thetas))[:, None] * nb + (b - bmin + 1)).ravel()
    hist = np.bincount(flat, weights=np.broadcast_to(weights, b.shape).ravel(),
                       minlength=len(thetas) * nb).reshape(len(thetas), nb)
    win = hist[:, :-2] + hist[:, 1:-1] + hist[:, 2:]  # win[:, m]: bins m-1..m+1 of bmin + m
    t, m = np.unravel_index(int(np.argmax(win)), win.shape)
    return thetas[t], (m + bmin + 0.5) * v, float(win[t, m])


def _refine(xy, normal, offset, inl, iterations=3):
    """Least-squares vertical plane on the points within inl; returns normal, offset, mask."""
    sel = np.abs(xy @ normal - offset) <= inl
    for _ in range(iterations):
        if sel.sum() < 3:
            break
        p = xy[sel]
        c = p.mean(axis=0)
        w, vec = np.linalg.eigh(np.cov((p - c).T))
        n = vec[:, 0]
        if n @ normal < 0:
            n = -n
        normal, offset = n, float(c @ n)
        sel = np.abs(xy @ normal - offset) <= inl
    return normal, offset, sel


def _segments(u, max_gap):
    """Index arrays (into u) of the runs of sorted u without a gap wider than max_gap."""
    order = np.argsort(u)
    cuts = np.flatnonzero(np.diff(u[order]) > max_gap) + 1
    return np.split(order, cuts)


def find_vertical_planes(xyz, cfg=None, ijk=None, vertical=None):
    """Large vertical planes of the surface voxels (module doc); each a dict, the inlier
    indices (into xyz) under "inliers"; wall planes have "bounding" True."""
    cfg = cfg or PlaneConfig()
    xyz = np.asarray(xyz, dtype=float)
    if ijk is None:
        ijk = voxel_indices(xyz, cfg.voxel_m)
    if vertical is None:
        vertical = vertical_mask(ijk)
    v, inl = cfg.voxel_m, cfg.inlier_distance_m
    xy_all, z_all = xyz[:, :2], xyz[:, 2]
    available = vertical & ~junction_mask(ijk, vertical)
    # A segment of min_area_m2 has at least that many cells, so at least as many voxels; the
    # peak's window may miss a few of the refined inliers: stop well below.
    min_votes = 0.5 * cfg.min_area_m2 / (v * v)
    planes = []
    for _ in range(cfg.max_planes):
        idx = np.flatnonzero(available)
        if len(idx) < min_votes:
            break
        cols, inverse, counts = np.unique(ijk[idx, :2], axis=0, return_inverse=True,
                                          return_counts=True)
        theta, d0, votes = _hough_peak((cols + 0.5) * v, counts.astype(float), cfg)
        if votes < min_votes:
            break
        n0 = np.array([np.cos(theta), np.sin(theta)])
        normal, offset, sel = _refine(xy_all[idx], n0, d0, inl)
        if not sel.any():  # cannot happen with a real peak; keeps the loop finite
            sel = np.abs(xy_all[idx] @ n0 - d0) <= 1.5 * v
        members = idx[sel]
        available[members] = False
        tangent = np.array([-normal[1], normal[0]])
        u_members = xy_all[members] @ tangent
        for seg in _segments(u_members, cfg.max_gap_m):
            plane = _describe(xy_all, z_all, members[seg], u_members[seg], normal, offset,
                              tangent, cfg)
            if plane is not None:
                planes.append(plane)
    return planes


def _describe(xy_all, z_all, inliers, u, normal, offset, tangent, cfg):
    """The segment as a plane dict when it is large enough, else None."""
    v, inl = cfg.voxel_m, cfg.inlier_distance_m
    z = z_all[inliers]
    width = float(u.max() - u.min() + v)
    height = float(z.max() - z.min() + v)
    cells = np.unique(np.stack([np.floor(u / v), np.floor(z / v)], axis=1), axis=0)
    area = len(cells) * v * v
    if area < cfg.min_area_m2 or width < cfg.min_width_m or height < cfg.min_height_m:
        return None
    u_all = xy_all @ tangent
    band = (u_all >= u.min() - 1e-9) & (u_all <= u.max() + 1e-9)
    band[inliers] = False
    s = xy_all[band] @ normal - offset
    front, behind = int((s > inl).sum()), int((s < -inl).sum())
    if behind > front:
        normal, offset, front, behind = -normal, -offset, behind, front
    behind_share = behind / (front + behind) if front + behind else 0.0
    return {"normal": [float(normal[0]), float(normal[1]), 0.0], "offset_m": float(offset),
            "area_m2": float(area), "width_m": width, "height_m": height,
            "voxels": int(len(inliers)), "behind_share": float(behind_share),
            "bounding": bool(behind_share <= cfg.max_behind_share), "inliers": inliers}


def floor_status(player_info):
    """(usable, text): whether the map's z = 0 is a floor, and what the player said about it."""
    if player_info is None:
        return False, "no player_info.json: the map frame is unknown"
    source = player_info.get("map_source", "")
    if source.startswith("floor fit") and player_info.get("floor_found"):
        return True, "fitted by the player (%s)" % player_info.get("floor_message", "")
    if source.startswith("parameter"):
        return True, "given by ~T_map_world (its z = 0 taken as the floor, not checked)"
    if source.startswith("fallback"):
        return False, "no floor found (%s); the map's z = 0 is only the lowest surface seen" % (
            player_info.get("floor_message") or "no reason given")
    return False, "no floor fit (map frame: %s)" % (source or "unknown")


def room_figures(xyz, cls, names, player_info, cfg=None):
    """Both figures with their voxel counts and the planes, for summary.json (module doc)."""
    cfg = cfg or PlaneConfig()
    xyz = np.asarray(xyz, dtype=float).reshape(-1, 3)
    cls = np.asarray(cls)
    ids = {name: cid for cid, name in names.items()}
    ijk = voxel_indices(xyz, cfg.voxel_m)
    vertical = vertical_mask(ijk)
    out = {}
    usable, text = floor_status(player_info)
    out["floor_source"] = text
    out["floor_plane_labelled_floor"] = None
    out["floor_plane_voxels"] = 0
    if usable:
        on = floor_plane_mask(ijk, vertical, cfg)
        n = int(on.sum())
        out["floor_plane_voxels"] = n
        if n and "floor" in ids:
            out["floor_plane_labelled_floor"] = float((cls[on] == ids["floor"]).sum()) / n
    planes = find_vertical_planes(xyz, cfg, ijk, vertical)
    walls = [p for p in planes if p["bounding"]]
    total = sum(p["voxels"] for p in walls)
    labelled = 0
    for p in planes:
        p["labelled_wall"] = (float((cls[p["inliers"]] == ids["wall"]).sum()) / p["voxels"]
                              if "wall" in ids else None)
        if p["bounding"] and "wall" in ids:
            labelled += int((cls[p["inliers"]] == ids["wall"]).sum())
        del p["inliers"]
    out["wall_plane_voxels"] = int(total)
    out["wall_planes_labelled_wall"] = labelled / total if total and "wall" in ids else None
    out["wall_planes"] = walls
    out["vertical_planes_not_bounding"] = [p for p in planes if not p["bounding"]]
    out["settings"] = dict(vars(cfg))
    return out
