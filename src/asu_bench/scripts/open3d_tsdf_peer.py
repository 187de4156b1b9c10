#!/usr/bin/env python3
"""Peer run for the mapping benchmark: integrates the same frames (intrinsics, poses, voxel size,
truncation) into Open3D's ScalableTSDFVolume, timing each integrate() call, extracts its mesh, and
measures the mean symmetric distance of both meshes (Open3D's and ours) to the ground-truth surface.

  open3d_tsdf_peer.py --frames DIR --our-mesh OUR.ply --json OUT.json

DIR is written by asu_mapping_bench --dump-frames: frames.json (intrinsics, voxel size,
truncation, depth range, poses T_map_optical), depth_NNNN.f32 (float32 metres, NaN = invalid),
rgb_NNNN.u8 (RGB bytes), gt_points.f32 (x y z float32 triples: the observed ground-truth surface).
Runs in the virtual environment made by scripts/bench_mapping.sh (pip package open3d-cpu).
"""
import argparse
import json
import os
import statistics
import time

import numpy as np
import open3d as o3d


def load_frames(directory):
    with open(os.path.join(directory, "frames.json")) as f:
        meta = json.load(f)
    w, h = meta["width_px"], meta["height_px"]
    frames = []
    for i, pose in enumerate(meta["T_map_optical"]):
        depth = np.fromfile(os.path.join(directory, "depth_%04d.f32" % i), dtype=np.float32).reshape(h, w)
        depth = np.nan_to_num(depth, nan=0.0)
        rgb = np.fromfile(os.path.join(directory, "rgb_%04d.u8" % i), dtype=np.uint8).reshape(h, w, 3)
        rgbd = o3d.geometry.RGBDImage.create_from_color_and_depth(
            o3d.geometry.Image(np.ascontiguousarray(rgb)), o3d.geometry.Image(np.ascontiguousarray(depth)),
            depth_scale=1.0, depth_trunc=meta["max_depth_m"], convert_rgb_to_intensity=False)
        extrinsic = np.linalg.inv(np.array(pose, dtype=np.float64).reshape(4, 4))  # camera <- map
        frames.append((rgbd, extrinsic))
    return meta, frames


def mean_symmetric_distance(mesh_path, gt_points):
    """0.5 * (mean distance from mesh vertices to the ground-truth points + mean distance from the
    ground-truth points to the mesh surface)."""
    mesh = o3d.io.read_triangle_mesh(mesh_path)
    if len(mesh.triangles) == 0:
        return float("inf"), 0
    gt = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(gt_points.astype(np.float64)))
    verts = o3d.geometry.PointCloud(mesh.vertices)
    to_gt = np.asarray(verts.compute_point_cloud_distance(gt))
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.t.geometry.TriangleMesh.from_legacy(mesh))
    to_mesh = scene.compute_distance(o3d.core.Tensor(gt_points.astype(np.float32))).numpy()
    return 0.5 * (float(to_gt.mean()) + float(to_mesh.mean())), len(mesh.triangles)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--frames", required=True)
    ap.add_argument("--our-mesh", required=True)
    ap.add_argument("--json", required=True)
    args = ap.parse_args()
    o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)
    meta, frames = load_frames(args.frames)
    k = meta["intrinsics"]
    intrinsic = o3d.camera.PinholeCameraIntrinsic(meta["width_px"], meta["height_px"], k["fx_px"], k["fy_px"],
                                                  k["cx_px"], k["cy_px"])
    volume = o3d.pipelines.integration.ScalableTSDFVolume(
        voxel_length=meta["voxel_size_m"], sdf_trunc=meta["truncation_distance_m"],
        color_type=o3d.pipelines.integration.TSDFVolumeColorType.RGB8)
    times_ms = []
    for rgbd, extrinsic in frames:
        t0 = time.perf_counter()
        volume.integrate(rgbd, intrinsic, extrinsic)
        times_ms.append(1000.0 * (time.perf_counter() - t0))
    mesh = volume.extract_triangle_mesh()
    o3d_mesh_path = os.path.join(args.frames, "open3d_mesh.ply")
    o3d.io.write_triangle_mesh(o3d_mesh_path, mesh)
    gt = np.fromfile(os.path.join(args.frames, "gt_points.f32"), dtype=np.float32).reshape(-1, 3)
    ours_m, ours_tris = mean_symmetric_distance(args.our_mesh, gt)
    theirs_m, theirs_tris = mean_symmetric_distance(o3d_mesh_path, gt)
    result = {
        "open3d_version": o3d.__version__,
        "open3d_ms_per_frame": statistics.median(times_ms),
        "open3d_chamfer_m": theirs_m,
        "open3d_triangles": theirs_tris,
        "fusion_chamfer_m": ours_m,
        "fusion_triangles": ours_tris,
        "gt_points": int(gt.shape[0]),
    }
    with open(args.json, "w") as f:
        json.dump(result, f, indent=2)
    print("open3d %s: %.2f ms/frame (median), chamfer %.4f m; ours: chamfer %.4f m"
          % (o3d.__version__, result["open3d_ms_per_frame"], theirs_m, ours_m))


if __name__ == "__main__":
    main()
