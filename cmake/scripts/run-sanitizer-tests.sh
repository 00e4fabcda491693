#!/usr/bin/env bash
# Builds the sanitizer build (cmake/scripts/build-sanitized.sh: ASan + UBSan,
# -O1 -g1) and runs every non-GUI test under it. Any sanitizer report (memory
# error, leak, undefined behaviour) aborts that test, so the script fails.
set -euo pipefail
cd "$(dirname "$0")/../.."
bash cmake/scripts/build-sanitized.sh
BUILD_DIR="${GW_ASAN_BUILD_DIR:-build-asan}"
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=0:strict_init_order=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
export QT_QPA_PLATFORM=offscreen
cd "$BUILD_DIR"
# LeakSanitizer suppressions cover third-party libraries only (tests/sanitizers/lsan.supp).
export LSAN_OPTIONS="suppressions=$(cd .. && pwd)/tests/sanitizers/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
# Tests that open a camera or a video (the videoio plugin) probe OpenCV's videoio back-ends (libusb, libgphoto2), whose
# process-lifetime allocations LeakSanitizer only attributes with full unwinding: they run
# apart with fast_unwind_on_malloc=0 (slow, so not for the whole suite).
camera_tests='OpenSource.DispatchesOnTheSpec:OpenCvIo.VideoIoIsMappedOnlyOnceAVideoCaptureIsAskedFor'
# The format check is the same in every build: run once, by run-tests.sh. So are the
# install and package tests (they install and package the main build, whose GUI this one
# lacks). So is the composite segmentation measure (64 views of 1024 x 1024 px through the whole perception: minutes under
# ASan; the same code runs under ASan in the perception tests' small scenes).
# Three sweeps repeat the same code paths with other numbers: under the sanitizers the closed-loop
# property sweep makes 20 seeded runs (60 in the main build), the yaw-symmetry convergence
# takes 2 of its 13 yaw offsets (45 deg, a generic one, and 180 deg, the half turn that swaps
# the fingers) for every scene and d.o.f., and the rendered closed loop (Scenes/ClosedLoop)
# runs 3 of its 10 cases: 4 d.o.f. with image noise, 6 d.o.f. with image noise, and the
# moments follower in 6 d.o.f.; the main build runs all of them. (Measured: 171 s and 448 s
# of the 1200 s of test time summed over the jobs, before the yaw sweep went from 5 offsets
# to 2 and the rendered loop from 10 cases to 3: docs/performance.md, section 5.)
export GW_PROPERTY_RUNS="${GW_PROPERTY_RUNS:-20}"
# The window-perception equality runs every shipped scene twice, 400 frames each in the main build;
# here the first 50 (window frames from the second on; the carried-threshold test compares its
# first 120 in the main build, 50 here): an eighth of its time (70 s of test time in a CI
# run's sanitizer suite at 400 frames).
export GW_WINDOW_LOOP_FRAMES="${GW_WINDOW_LOOP_FRAMES:-50}"
yaw_subset=$(printf '*YawSymmetry.*_yaw%s:' 0 15 30 60 75 90 105 120 135 150 165)
loop_subset=$(printf 'Scenes/ClosedLoop.Converges/%s:' default_4dof_0 default_4dof_1 default_6dof_3 \
  plate_with_hole_4dof_4 connector_4dof_5 default_4dof_7 plate_with_hole_4dof_8)
# Two tests were 470 s of the 1410 s of test time (on 2 cores ~4 of the suite's ~12 minutes),
# repeating on more data what smaller tests run under the sanitizers; the main build runs both whole:
# - ImageSearch.ThousandsOfCompatiblePairsArePrunedByBoundAndSaidSo (357 s) runs its branch and
#   bound over the 4720 pairs of its jagged JPEG here, not the brute force it is compared with
#   (GW_SKIP_LARGE_ORACLES): GraspSearch.ExhaustiveRefinementIsAtLeastAsGood and the image-search
#   tests on small shapes run the brute force under the sanitizers.
# - LeaveOneObjectOut.DevViewsHeldOutScoresComeFromTheOtherObjectsChoice (115 s) is left out: the
#   same leave-one-object-out code on the 25 Jacquard views; the synthetic LeaveOneObjectOut tests
#   run it here, and the OpenCV table race it once caught has its own test
#   (FloorModel.ThreadsFittingAtOnceGiveTheSameModelAsOne).
export GW_SKIP_LARGE_ORACLES=1
bigger_data='LeaveOneObjectOut.DevViewsHeldOutScoresComeFromTheOtherObjectsChoice'
# This build registers each GoogleTest executable as GW_TEST_SHARDS CTest tests (one process
# per shard, not per test: cmake/GwHelpers.cmake), so the tests left out are named in
# GoogleTest's filter; the format, size, install and package checks are CTest tests of their own.
export GTEST_FILTER="-CompositeSegmentation.*:${yaw_subset}${loop_subset}${camera_tests}:${bigger_data}"
ctest --output-on-failure -j "$(nproc)" --timeout 1200 -E "^Style\\.|^Package\\."
LSAN_OPTIONS="$LSAN_OPTIONS:fast_unwind_on_malloc=0" tests/gw_test_sources --gtest_filter="$camera_tests"
LSAN_OPTIONS="$LSAN_OPTIONS:fast_unwind_on_malloc=0" tests/gw_test_common --gtest_filter="$camera_tests"
