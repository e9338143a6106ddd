"""A sweep through Dask in chunks gives the same bits as one call."""

import math

import numpy as np
import pytest

import fracosc

import distributed  # noqa: E402  (installed by python/ci.sh; a missing one fails)


def params(n):
    rng = np.random.default_rng(7)
    m = rng.uniform(0.5, 2.0, n)
    c = rng.uniform(1.0, 40.0, n)
    k = rng.uniform(100.0, 800.0, n)
    alpha = rng.uniform(0.1, 0.95, n)
    return m, c, k, alpha


def test_dask_chunks_equal_one_sweep():
    m, c, k, alpha = params(24)
    t = np.linspace(0.0, 2.0, 41)
    force = fracosc.Force.exp(math.e, -6.0, 0.0)
    whole = fracosc.sweep(m, c, k, alpha, t, force=force)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        chunks = [slice(i, i + 5) for i in range(0, 24, 5)]
        futures = [client.submit(fracosc.sweep, m[s], c[s], k[s], alpha[s], t, force=force,
                                 pure=False)
                   for s in chunks]
        parts = client.gather(futures)
    for name in ("y", "ydot", "y_error", "ydot_error"):
        got = np.concatenate([getattr(p, name) for p in parts])
        assert np.array_equal(got, getattr(whole, name)), name
    assert list(np.concatenate([p.method for p in parts])) == list(whole.method)
    # and one set alone through solve is the same again
    one = fracosc.solve((m[3], c[3], k[3], alpha[3]), t, force=force)
    assert np.array_equal(one.y, whole.y[3])


def test_sweep_broadcasts_parameter_grids():
    c = np.array([5.0, 20.0, 60.0])[:, None]
    alpha = np.array([0.25, 0.5, 0.75, 0.95])[None, :]
    t = np.linspace(0.0, 1.0, 6)
    s = fracosc.sweep(1.0, c, 400.0, alpha, t)
    assert s.y.shape == (3, 4, 6) and s.method.shape == (3, 4)
    r = fracosc.solve((1.0, 60.0, 400.0, 0.5), t)
    assert np.array_equal(s.y[2, 1], r.y)
