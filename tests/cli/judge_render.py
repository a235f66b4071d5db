#!/usr/bin/env python3
"""Judges one ppom-compare --json result against bounds; prints each broken bound and exits 1 if any.
Usage: judge_render.py JSON MIN_BOTH_COVERED MAX_MISMATCH_PER_SILHOUETTE MAX_DEPTH_P95 MIN_PSNR"""
import json
import sys

m = json.loads(sys.argv[1])
min_covered = int(sys.argv[2])
max_mismatch, max_depth, min_psnr = map(float, sys.argv[3:6])
bad = []
if not m["bothCovered"] > min_covered:
    bad.append("covers %d pixels with the reference, expected > %d" % (m["bothCovered"], min_covered))
if not m["mismatchPerSilhouette"] <= max_mismatch:
    bad.append("mismatch %.3f per silhouette pixel > %g" % (m["mismatchPerSilhouette"], max_mismatch))
if not m["depthP95"] <= max_depth:
    bad.append("depth p95 %.4f height scales > %g" % (m["depthP95"], max_depth))
if not m["psnr"] >= min_psnr:
    bad.append("PSNR %.2f dB < %g" % (m["psnr"], min_psnr))
for b in bad:
    print("FAIL: " + b)
sys.exit(1 if bad else 0)
