"""A parameter sweep of the paper's Fig. 2 case over (c, alpha), in chunks on a Dask cluster.

Each chunk is one `fracosc.sweep` call (parallel over its parameter sets in Rust); the chunks
give the same bits as one call. On a real cluster, pass its scheduler address to Client().
"""
import numpy as np
import fracosc
from dask.distributed import Client, LocalCluster

if __name__ == "__main__":
    c, alpha = np.meshgrid(np.linspace(1.0, 60.0, 40), np.linspace(0.05, 0.95, 40), indexing="ij")
    c, alpha = c.ravel(), alpha.ravel()
    t = np.linspace(0.0, 2.0, 201)
    force = fracosc.Force.exp(np.e, -6.0, 0.0)
    with LocalCluster(n_workers=2, threads_per_worker=1) as cluster, Client(cluster) as client:
        chunks = np.array_split(np.arange(c.size), 8)
        futures = [client.submit(fracosc.sweep, 1.0, c[i], 400.0, alpha[i], t, force=force) for i in chunks]
        y = np.concatenate([f.y for f in client.gather(futures)])
    assert np.array_equal(y, fracosc.sweep(1.0, c, 400.0, alpha, t, force=force).y)
    peak = y.max(axis=1).reshape(40, 40)
    print(f"{c.size} parameter sets; peak response from {peak.min():.3e} to {peak.max():.3e}")
