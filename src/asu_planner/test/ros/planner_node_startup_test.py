#!/usr/bin/python3
"""rostest of asu_planner_node's start-up checks: bad parameters stop the node with a non-zero
exit status and a message naming the parameter."""
import subprocess
import unittest

import rostest


def run_node(name, *args):
    cmd = ["rosrun", "asu_planner", "asu_planner_node", "__name:=" + name] + list(args)
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=60)
    return proc.returncode, proc.stderr.decode("utf-8", "replace")


class PlannerNodeStartupTest(unittest.TestCase):
    def test_bad_parameters_are_named(self):
        cases = [
            ("_objective:=curiosity", "~objective"),
            ("_path:=teleport", "~path"),
            ("_camera:=sideways", "~camera"),
            ("_movement_form:=square", "~movement_form"),
            ("_nbv_strategy:=tsp", "~nbv_strategy"),
            ("_tour_gain_fraction:=2.0", "~tour_gain_fraction"),
            ("_tour_max_clusters:=0", "~tour_max_clusters"),
            ("_tour_region_m:=many", "~tour_region_m"),
            ("_alpha:=-1.0", "alpha"),
            ("_beta:=many", "~beta"),
            ("_vsf_cell_m:=0.0", "~vsf_cell_m"),
            ("_lattice_cell_m:=1.0", "~lattice_cell_m"),
            ("_azimuth_bins:=0", "azimuth_bins"),
            ("_view_clearance_m:=-0.1", "view_clearance_m"),
            ("_max_range_m:=0.1", "max_range_m"),
            ("_eta:=0", "eta"),
            ("_field_weight:=1.5", "field_weight"),
            ("_max_linear_speed_mps:=0", "max_linear_speed_mps"),
            ("_control_rate_hz:=0", "~control_rate_hz"),
            ("_stop_information:=-5", "stop_information"),
            ("_map_frame:=", "~map_frame"),
        ]
        for i, (arg, name) in enumerate(cases):
            status, err = run_node("planner_bad_param_%d" % i, arg)
            self.assertNotEqual(status, 0, arg + ": " + err)
            self.assertIn(name, err, arg + ": " + err)


if __name__ == "__main__":
    rostest.rosrun("asu_planner", "planner_node_startup_test", PlannerNodeStartupTest)
