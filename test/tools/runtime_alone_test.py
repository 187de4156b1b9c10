#!/usr/bin/python3
"""The runtime packages build without the simulator, the bench and the evaluation (issue #20).

A robot computer installs asu_core, asu_msgs, asu_ros_common, asu_fusion, asu_occupancy,
asu_semantic, asu_planner and asu_telemetry only (docs: ARCHITECTURE.md, section 2). Checks:
  1. no build, export or run dependency of theirs (package.xml) and no non-comment line of their
     CMakeLists.txt names asu_sim, asu_bench or asu_eval; test dependencies are allowed (the
     rostests that feed a node from the simulator run where the simulator is installed);
  2. none of their C++ sources or headers includes asu_sim/, asu_bench/ or asu_eval/ headers,
     and none of their Python files imports those packages (tests excepted, as in 1);
  3. CMake configures a scratch catkin workspace holding only the runtime packages, with
     testing on: a find_package() of a package that is not there fails it.
A full build of that workspace is too slow for the suite: by hand (catkin_make
--only-pkg-with-deps <the eight>, -j2, nice 15, 2 cores), 208 s for the packages and 180 s more
for their tests, whose gtests all pass there (2026-12-24).

usage: runtime_alone_test.py REPO_DIR [SCRATCH_DIR]
"""
import os
import re
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET

RUNTIME = ["asu_core", "asu_msgs", "asu_ros_common", "asu_fusion", "asu_occupancy",
           "asu_semantic", "asu_planner", "asu_telemetry"]
FORBIDDEN = ["asu_sim", "asu_bench", "asu_eval"]
NON_TEST_DEPENDS = ["depend", "build_depend", "build_export_depend", "exec_depend",
                    "run_depend", "buildtool_depend"]
NAME = re.compile(r"\b(%s)\b" % "|".join(FORBIDDEN))
CPP_INCLUDE = re.compile(r'^\s*#\s*include\s*[<"](%s)/' % "|".join(FORBIDDEN))
PY_IMPORT = re.compile(r"^\s*(from|import)\s+(%s)\b" % "|".join(FORBIDDEN))


def check_manifest(pkg_dir, pkg):
    problems = []
    root = ET.parse(os.path.join(pkg_dir, "package.xml")).getroot()
    for tag in NON_TEST_DEPENDS:
        for element in root.findall(tag):
            if (element.text or "").strip() in FORBIDDEN:
                problems.append("%s/package.xml: <%s>%s" % (pkg, tag, element.text.strip()))
    with open(os.path.join(pkg_dir, "CMakeLists.txt")) as f:
        for number, line in enumerate(f, 1):
            code = line.split("#", 1)[0]
            if NAME.search(code):
                problems.append("%s/CMakeLists.txt:%d: %s" % (pkg, number, line.strip()))
    return problems


def check_sources(pkg_dir, pkg):
    problems = []
    for folder, dirs, files in os.walk(pkg_dir):
        dirs[:] = [d for d in dirs if not d.startswith(".")]
        relative = os.path.relpath(folder, pkg_dir)
        in_tests = relative == "test" or relative.startswith("test" + os.sep)
        for name in files:
            path = os.path.join(folder, name)
            if name.endswith((".h", ".hpp", ".cpp", ".cc")):
                pattern = CPP_INCLUDE
            elif name.endswith(".py") and not in_tests:
                pattern = PY_IMPORT
            else:
                continue
            with open(path, errors="replace") as f:
                for number, line in enumerate(f, 1):
                    if pattern.search(line):
                        problems.append("%s:%d: %s" % (os.path.relpath(path, os.path.dirname(
                            pkg_dir)), number, line.strip()))
    return problems


def configure_alone(src_dir, scratch):
    ws_src = os.path.join(scratch, "src")
    os.makedirs(ws_src)
    os.symlink("/usr/share/catkin/cmake/toplevel.cmake", os.path.join(ws_src, "CMakeLists.txt"))
    for pkg in RUNTIME:
        os.symlink(os.path.join(src_dir, pkg), os.path.join(ws_src, pkg))
    build = os.path.join(scratch, "build")
    os.makedirs(build)
    env = dict(os.environ)
    # Nothing from a sourced workspace (which holds asu_sim) may be found: system packages only.
    for key in ["CMAKE_PREFIX_PATH", "ROS_PACKAGE_PATH", "PKG_CONFIG_PATH", "PYTHONPATH",
                "LD_LIBRARY_PATH", "ROSLISP_PACKAGE_DIRECTORIES"]:
        env.pop(key, None)
    env["PATH"] = "/usr/bin:/bin:/usr/sbin:/sbin"
    command = ["cmake", ws_src, "-DCATKIN_DEVEL_PREFIX=" + os.path.join(scratch, "devel"),
               "-DCMAKE_INSTALL_PREFIX=" + os.path.join(scratch, "install"),
               "-DCMAKE_BUILD_TYPE=Release", "-DCATKIN_ENABLE_TESTING=ON",
               "-DPYTHON_EXECUTABLE=/usr/bin/python3", "-DPython3_EXECUTABLE=/usr/bin/python3"]
    start = time.monotonic()
    result = subprocess.run(command, cwd=build, env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, universal_newlines=True)
    seconds = time.monotonic() - start
    found = re.findall(r"~~  - (\S+)", result.stdout)
    return result.returncode, result.stdout, seconds, found


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    src_dir = os.path.join(os.path.realpath(sys.argv[1]), "src")
    problems = []
    for pkg in RUNTIME:
        pkg_dir = os.path.join(src_dir, pkg)
        problems += check_manifest(pkg_dir, pkg) + check_sources(pkg_dir, pkg)
    for p in problems:
        print("FAIL", p)
    print("%s: %d problem(s) in the manifests and sources" % (
        "FAIL" if problems else "ok", len(problems)))

    with tempfile.TemporaryDirectory(prefix="asu_runtime_alone_") as tmp:
        scratch = sys.argv[2] if len(sys.argv) == 3 else tmp
        rc, log, seconds, found = configure_alone(src_dir, scratch)
    if rc != 0:
        print(log[-6000:])
        print("FAIL: the runtime packages alone do not configure (cmake exit %d, %.1f s)" % (
            rc, seconds))
    else:
        print("ok: the runtime packages alone configure in %.1f s (%s)" % (
            seconds, " ".join(found)))
    if sorted(found) != sorted(RUNTIME) and rc == 0:
        print("FAIL: catkin found %s, expected %s" % (sorted(found), sorted(RUNTIME)))
        rc = 1
    return 1 if problems or rc != 0 else 0


if __name__ == "__main__":
    sys.exit(main())
