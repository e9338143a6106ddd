"""The paper's Fig. 2: y'' + 20 D^(pi/4) y + 400 y = e^(-6t) from rest, and its G(t)."""
import numpy as np, fracosc

t = np.linspace(0.0, 2.0, 401)
osc = fracosc.Oscillator(m=1.0, c=20.0, k=400.0, alpha=np.pi / 4)
r = fracosc.solve(osc, t, force=fracosc.Force.exp(np.e, -6.0, 0.0))
print(f"max y = {r.y.max():.6e} at t = {t[r.y.argmax()]:.3f} ({r.method}, max error {r.y_error.max():.1e})")
try:
    import matplotlib.pyplot as plt
    plt.plot(t, r.y, label="y(t)"); plt.plot(t, fracosc.green(1.0, 20.0, 400.0, np.pi / 4, t) / 50, "--", label="G(t)/50")
    plt.xlabel("t"); plt.legend(); plt.savefig("fig2.png", dpi=120); print("wrote fig2.png")
except ImportError:
    print("matplotlib is not installed: no plot")
