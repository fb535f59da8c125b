#!/usr/bin/env python3
"""Table of benches/step_response.rs: per-sample medians and kendali / min(hand loops).

Usage: cargo bench -p kendali-benches --bench step_response && python3 tools/bench_ratios.py [target-dir]
Reads <target-dir>/criterion/step_response_<n>_states/<variant>/<kind>/new/estimates.json.
"""
import json
import os
import sys

SAMPLES = 10_001
target = sys.argv[1] if len(sys.argv) > 1 else os.environ.get("CARGO_TARGET_DIR", "target")
root = os.path.join(target, "criterion")


def median_ns(n, variant, kind):
    path = os.path.join(root, f"step_response_{n}_states", variant, kind, "new", "estimates.json")
    with open(path) as f:
        return json.load(f)["median"]["point_estimate"] / SAMPLES


print("| n | response | kendali ns/sample | kendali (continuous) | hand static | hand gemv | ratio |")
print("|---:|---|---:|---:|---:|---:|---:|")
for n in (2, 10, 17, 40):
    for kind in ("step", "forced"):
        k, kc, s, g = (median_ns(n, v, kind) for v in ("kendali", "kendali_continuous", "hand_static", "hand_gemv"))
        print(f"| {n} | {kind} | {k:.2f} | {kc:.2f} | {s:.2f} | {g:.2f} | {k / min(s, g):.2f} |")
