#!/usr/bin/python3
"""Peer benchmark of the merge (issue 5, step 8): the same frames through Open3D (Debian's
python3-open3d) and through `colorscan-cli merge`, in one run: time and pose errors side by side.

Open3D pipeline, tuned as its own tutorials tune it ("Global registration", "Multiway
registration", "Colored point cloud registration"):
  - voxel 2 mm; normals by KDTreeSearchParamHybrid(radius 2 x voxel, max_nn 30); FPFH radius
    5 x voxel, max_nn 100;
  - every pair: registration_ransac_based_on_feature_matching, mutual filter, distance
    1.5 x voxel, point-to-point, 3 points a sample, edge-length (0.9) and distance checkers,
    RANSACConvergenceCriteria(100000, 0.999);
  - ICP refinement, point to plane, on voxel 2 / 1 / 0.5 mm with a correspondence distance that
    shrinks level by level (1.5 x voxel: 3 / 1.5 / 0.75 mm), 50 / 30 / 14 iterations;
  - pairs with ICP fitness >= 0.3 become edges (consecutive frames "certain", the others
    "uncertain" loop closures), information from get_information_matrix_from_point_clouds;
    global_optimization with Levenberg-Marquardt, max_correspondence_distance 0.75 mm,
    edge_prune_threshold 0.25, preference_loop_closure 0.1, reference node 0;
  - initial node poses from the chain of consecutive pairs (the tutorial's odometry).
Both get the same object points: the support is cut away with the plane our merge found from
the data (registration.json's support_plane, 0.5 mm margin), since Open3D has no support removal.

Usage: bench/merge_peer_open3d.py PROJECT COLORSCAN_CLI
(PROJECT from `colorscan-cli scan --rig sim --frames 16 --out PROJECT`; its ground_truth/ is
read for the errors only.)
"""
import json
import resource
import subprocess
import sys
import time

import numpy as np
import open3d as o3d

VOXEL = 2.0


def rotation_deg(m):
    c = (np.trace(m[:3, :3]) - 1) / 2
    return float(np.degrees(np.arccos(np.clip(c, -1, 1))))


def pose_errors(estimated, truth, centre):
    rot, trans = [], []
    for est, tru in zip(estimated, truth):
        if est is None:
            rot.append(float("nan")), trans.append(float("nan"))
            continue
        err = est @ np.linalg.inv(tru)
        rot.append(rotation_deg(err))
        trans.append(float(np.linalg.norm(err[:3, :3] @ centre + err[:3, 3] - centre)))
    return rot, trans


def load_frames(project, plane):
    manifest = json.load(open(project + "/project.json"))
    clouds = []
    for frame in manifest["frames"]:
        pcd = o3d.io.read_point_cloud(project + "/" + frame["file"])
        pts = np.asarray(pcd.points)
        keep = pts @ plane[:3] + plane[3] >= 0.5
        clouds.append(pcd.select_by_index(np.nonzero(keep)[0]))
    return clouds


def preprocess(pcd, voxel):
    down = pcd.voxel_down_sample(voxel)
    down.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=2 * voxel, max_nn=30))
    return down


def open3d_merge(clouds):
    reg = o3d.pipelines.registration
    levels = [(2.0, 3.0, 50), (1.0, 1.5, 30), (0.5, 0.75, 14)]
    pyramids = [[preprocess(c, v) for v, _, _ in levels] for c in clouds]
    coarse = [preprocess(c, VOXEL) for c in clouds]
    features = [reg.compute_fpfh_feature(c, o3d.geometry.KDTreeSearchParamHybrid(radius=5 * VOXEL, max_nn=100))
                for c in coarse]
    n = len(clouds)
    results = {}
    for i in range(n):
        for j in range(i + 1, n):
            ransac = reg.registration_ransac_based_on_feature_matching(
                coarse[j], coarse[i], features[j], features[i], True, 1.5 * VOXEL,
                reg.TransformationEstimationPointToPoint(False), 3,
                [reg.CorrespondenceCheckerBasedOnEdgeLength(0.9), reg.CorrespondenceCheckerBasedOnDistance(1.5 * VOXEL)],
                reg.RANSACConvergenceCriteria(100000, 0.999))
            t = ransac.transformation
            icp = None
            for level, (_, distance, iterations) in enumerate(levels):
                icp = reg.registration_icp(pyramids[j][level], pyramids[i][level], distance, t,
                                           reg.TransformationEstimationPointToPlane(),
                                           reg.ICPConvergenceCriteria(max_iteration=iterations))
                t = icp.transformation
            info = reg.get_information_matrix_from_point_clouds(pyramids[j][-1], pyramids[i][-1], levels[-1][1], t)
            results[(i, j)] = (t, icp.fitness, info)
    # The tutorial's graph: odometry along consecutive frames, the other pairs as loop closures.
    graph = reg.PoseGraph()
    odometry = np.identity(4)
    graph.nodes.append(reg.PoseGraphNode(odometry))
    for k in range(1, n):
        odometry = odometry @ results[(k - 1, k)][0]
        graph.nodes.append(reg.PoseGraphNode(odometry.copy()))
    for (i, j), (t, fitness, info) in results.items():
        if j == i + 1 or fitness >= 0.3:
            graph.edges.append(reg.PoseGraphEdge(j, i, t, info, uncertain=(j != i + 1)))
    option = reg.GlobalOptimizationOption(max_correspondence_distance=levels[-1][1], edge_prune_threshold=0.25,
                                          preference_loop_closure=0.1, reference_node=0)
    reg.global_optimization(graph, reg.GlobalOptimizationLevenbergMarquardt(),
                            reg.GlobalOptimizationConvergenceCriteria(), option)
    return [np.asarray(node.pose) for node in graph.nodes]


def main():
    project, cli = sys.argv[1], sys.argv[2]
    start = time.perf_counter()
    subprocess.run([cli, "merge", project, "--quiet", "--allow-unregistered"], check=True)
    ours_s = time.perf_counter() - start
    ours_cpu = resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime
    registration = json.load(open(project + "/registration.json"))
    ours = [np.array(f["model_from_frame"]) if f["registered"] else None for f in registration["frames"]]
    plane = np.array(registration["support_plane"])

    truth = json.load(open(project + "/ground_truth/poses.json"))["frames"]
    truth_poses = [np.array(f["model_from_frame"]) for f in truth]
    centre = np.array(truth[0]["world_from_object"])[:3, 3]

    clouds = load_frames(project, plane)
    points = sum(len(np.asarray(c.points)) for c in clouds)
    start, cpu_start = time.perf_counter(), time.process_time()
    theirs = open3d_merge(clouds)
    theirs_s = time.perf_counter() - start
    theirs_cpu = time.process_time() - cpu_start

    ours_rot, ours_trans = pose_errors(ours, truth_poses, centre)
    theirs_rot, theirs_trans = pose_errors(theirs, truth_poses, centre)
    print(f"frames {len(clouds)}, object points {points}")
    print("| pipeline | wall time (s) | CPU time (s) | max rotation error (deg) | max translation error at the centre (mm) | frames within 0.05 deg / 0.05 mm |")
    print("|---|---|---|---|---|---|")
    for name, secs, cpu, rot, trans in (("colorscan merge", ours_s, ours_cpu, ours_rot, ours_trans),
                                        ("Open3D 0.16 (FPFH+RANSAC, ICP, pose graph)", theirs_s, theirs_cpu, theirs_rot,
                                         theirs_trans)):
        good = sum(1 for r, t in zip(rot, trans) if r < 0.05 and t < 0.05)
        print(f"| {name} | {secs:.1f} | {cpu:.1f} | {np.nanmax(rot):.4f} | {np.nanmax(trans):.4f} | {good} of {len(rot)} |")
    print(f"ratios (Open3D / colorscan): time {theirs_s / ours_s:.2f}, max rotation error "
          f"{np.nanmax(theirs_rot) / max(np.nanmax(ours_rot), 1e-12):.2f}, max translation error "
          f"{np.nanmax(theirs_trans) / max(np.nanmax(ours_trans), 1e-12):.2f}")


if __name__ == "__main__":
    main()
