#!/usr/bin/env python3
"""scikit-learn and toorad side by side on identical data: RadiusNeighborsClassifier and KMeans.

    python3 bench/compare_sklearn.py build/release/bench

Needs python3-sklearn (Debian), used here only, never by the build.

Neighbors: 20,000 training points in [0, 1]^4 with 3 spatially coherent labels (10 % noise) and
4,096 queries, r = 0.1. Times scikit-learn's predict with each of its algorithms, runs
bench_neighbors on the same file (TOORAD_NEIGHBORS_DATA) and checks that toorad predicts exactly
what scikit-learn predicts, for uniform and for distance weights.

K-means: clustered 4-D sets (Gaussian blobs, with and without a uniform background) and one
unclustered set; scikit-learn's KMeans (defaults: k-means++, n_init 10, lloyd) over 5 random
states against toorad's kmeans with its defaults (bench_kmeans, TOORAD_KMEANS_DATA). toorad must
reach scikit-learn's best inertia within 1 %.
Exit status 1 if any check fails.
"""
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
from sklearn.cluster import KMeans
from sklearn.neighbors import RadiusNeighborsClassifier

RADIUS = 0.1


def write_rows(f, rows, labels=None):
    for i, row in enumerate(rows):
        line = " ".join(repr(float(v)) for v in row)
        f.write(line + (f" {int(labels[i])}\n" if labels is not None else "\n"))


def neighbors(bench_dir, tmp):
    rng = np.random.default_rng(2019)
    x = rng.random((20000, 4))
    s = x.sum(axis=1)
    y = np.where(s < 1.7, 0, np.where(s < 2.3, 1, 2))
    noisy = rng.random(len(x)) < 0.1
    y[noisy] = rng.integers(0, 3, noisy.sum())
    q = rng.random((4096, 4))
    data = os.path.join(tmp, "neighbors.txt")
    predictions = os.path.join(tmp, "predictions.txt")
    with open(data, "w") as f:
        f.write(f"{len(x)} {len(q)}\n")
        write_rows(f, x, y)
        write_rows(f, q)

    print("Radius neighbors, 20,000 points in [0,1]^4, r = 0.1: scikit-learn predictions/s (best of 3):")
    reference = {}
    for weights in ("uniform", "distance"):
        for algorithm in ("auto", "ball_tree", "kd_tree", "brute"):
            clf = RadiusNeighborsClassifier(radius=RADIUS, weights=weights, algorithm=algorithm, outlier_label=0)
            clf.fit(x, y)
            best = float("inf")
            for _ in range(3):
                t0 = time.perf_counter()
                pred = clf.predict(q)
                best = min(best, time.perf_counter() - t0)
            reference.setdefault(weights, pred)
            agree = "" if np.array_equal(pred, reference[weights]) else " (differs from auto)"
            print(f"  {weights:8s} {algorithm:9s} {len(q) / best / 1e3:9.1f} k/s{agree}")
    env = dict(os.environ, TOORAD_NEIGHBORS_DATA=data, TOORAD_NEIGHBORS_PREDICTIONS=predictions)
    out = subprocess.run([os.path.join(bench_dir, "bench_neighbors"), "--benchmark_min_time=0.5",
                          "--benchmark_filter=Predict|Veto|Nanoflann"],
                         env=env, check=True, capture_output=True, text=True).stdout
    print("  toorad, bench_neighbors on the same file:")
    print("\n".join("    " + line for line in out.splitlines() if line.startswith("BM_")))
    got = np.loadtxt(predictions, dtype=int)
    ok = True
    for k, weights in enumerate(("uniform", "distance")):
        mine = got[k * len(q):(k + 1) * len(q)]
        same = int(np.sum(mine == reference[weights]))
        print(f"  predictions identical to scikit-learn ({weights}): {same} / {len(q)}")
        ok = ok and same == len(q)
    return ok


def kmeans_sets():
    rng = np.random.default_rng(7)
    centres = rng.uniform(-1, 1, (8, 4))
    sets = []
    for n, k, sigma, background in ((5000, 3, 0.15, 0.0), (20000, 3, 0.15, 0.2), (20000, 5, 0.1, 0.1),
                                    (10000, 8, 0.2, 0.0), (20000, 3, None, 1.0)):
        if sigma is None:
            x = rng.uniform(-1, 1, (n, 4))
            name = f"uniform n={n} k={k}"
        else:
            labels = rng.integers(0, k, n)
            x = centres[labels] + sigma * rng.standard_normal((n, 4))
            uniform = rng.random(n) < background
            x[uniform] = rng.uniform(-1.5, 1.5, (int(uniform.sum()), 4))
            name = f"blobs n={n} k={k} sigma={sigma} background={background:.0%}"
        sets.append((name, x, k))
    return sets


def kmeans(bench_dir, tmp):
    print("K-means (defaults), inertia: scikit-learn best and worst of random_state 0..4 vs toorad:")
    ok = True
    for name, x, k in kmeans_sets():
        inertias = []
        t0 = time.perf_counter()
        for seed in range(5):
            inertias.append(KMeans(n_clusters=k, n_init=10, random_state=seed).fit(x).inertia_)
        sk_time = (time.perf_counter() - t0) / 5
        data = os.path.join(tmp, "kmeans.txt")
        result = os.path.join(tmp, "kmeans_result.txt")
        with open(data, "w") as f:
            f.write(f"{len(x)} {k}\n")
            write_rows(f, x)
        env = dict(os.environ, TOORAD_KMEANS_DATA=data, TOORAD_KMEANS_RESULT=result)
        t0 = time.perf_counter()
        subprocess.run([os.path.join(bench_dir, "bench_kmeans"), "--benchmark_filter=none"], env=env, check=True,
                       capture_output=True)
        toorad_time = time.perf_counter() - t0
        with open(result) as f:
            mine, iterations = f.read().split()
        mine = float(mine)
        ratio = mine / min(inertias)
        verdict = "ok" if ratio <= 1.01 else "FAIL"
        ok = ok and ratio <= 1.01
        print(f"  {name:44s} sklearn {min(inertias):12.4f} .. {max(inertias):12.4f} ({sk_time:5.2f} s)"
              f"   toorad {mine:12.4f} ({toorad_time:5.2f} s incl. reading)  ratio {ratio:.5f} {verdict}")
    return ok


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    with tempfile.TemporaryDirectory() as tmp:
        ok = neighbors(sys.argv[1], tmp)
        ok = kmeans(sys.argv[1], tmp) and ok
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
