"""Do the CPU's code paths change numbers here, and what do they cost? Each library's result under each
setting, as a hash, and the time of one MLP update on one thread (300 updates after the hashed ones):
a 3-layer MLP after 50 Adam steps (torch: kernel family, MKL branch), numpy's exp/log1p/tanh/arctan2 over
10^6 values (its SIMD variants) and a 3x3 and a 200x200 product (OpenBLAS's kernel set). Every setting
runs in its own process: unpinned with the variables given, then under each pin level with the caller's
values set (the pin overrides them).

    python experiments/diagnostics/code_paths.py [--out DIR]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

PROBE = r'''
import hashlib, json, prompted_explore, numpy as np, torch
h = lambda a: hashlib.md5(np.ascontiguousarray(a).tobytes()).hexdigest()[:10]
torch.manual_seed(0)
net = torch.nn.Sequential(torch.nn.Linear(40, 256), torch.nn.ReLU(), torch.nn.Linear(256, 256), torch.nn.ReLU(), torch.nn.Linear(256, 8))
opt = torch.optim.Adam(net.parameters(), 3e-4)
x = torch.randn(256, 40)
for _ in range(50):
    y = net(x)
    loss = (torch.tanh(y) ** 2).mean() + torch.distributions.Normal(y, 1.0).log_prob(y * 0.5).sum(-1).mean()
    opt.zero_grad(); loss.backward(); opt.step()
v = np.linspace(0, 10, 1_000_000)
r = np.random.default_rng(0); a, b, big = r.standard_normal((3, 3)), r.standard_normal((3, 3)), r.standard_normal((200, 200))
import time
torch.set_num_threads(1)
t = time.perf_counter()
for _ in range(300):
    loss = (torch.tanh(net(x)) ** 2).mean()
    opt.zero_grad(); loss.backward(); opt.step()
update_ms = (time.perf_counter() - t) / 300 * 1000
print(json.dumps({"torch_capability": torch.backends.cpu.get_cpu_capability(), "update_ms_1_thread": f"{update_ms:.2f}",
    "mlp": h(torch.cat([p.detach().flatten() for p in net.parameters()]).numpy()),
    "numpy_transcendental": h(np.stack([np.exp(v), np.log1p(v), np.tanh(v), np.arctan2(v, v + 1)])),
    "openblas_3x3": h(a @ b), "openblas_200": h(big @ big)}))
'''
SETTINGS = {
    "unpinned, CPU's own choice": {},
    "unpinned, ATEN_CPU_CAPABILITY=avx2": {"ATEN_CPU_CAPABILITY": "avx2"},
    "unpinned, ATEN_CPU_CAPABILITY=default": {"ATEN_CPU_CAPABILITY": "default"},
    "unpinned, default + MKL_CBWR=COMPATIBLE": {"ATEN_CPU_CAPABILITY": "default", "MKL_CBWR": "COMPATIBLE"},
    "unpinned, numpy without X86_V4": {"NPY_DISABLE_CPU_FEATURES": "X86_V4 AVX512_ICL AVX512_SPR"},
    "unpinned, OPENBLAS_CORETYPE=Haswell": {"OPENBLAS_CORETYPE": "Haswell"},
    "unpinned, ATEN avx2 + MKL_CBWR=AVX2": {"ATEN_CPU_CAPABILITY": "avx2", "MKL_CBWR": "AVX2"},
    "pin avx2, caller sets avx512": {"ATEN_CPU_CAPABILITY": "avx512"},
    "pin avx2, caller sets avx2": {"ATEN_CPU_CAPABILITY": "avx2"},
    "pin avx2, caller sets default": {"ATEN_CPU_CAPABILITY": "default"},
    "pin strict, caller sets avx512": {"ATEN_CPU_CAPABILITY": "avx512"},
    "pin strict, caller sets default": {"ATEN_CPU_CAPABILITY": "default"},
}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", type=Path)
    args = ap.parse_args()
    from prompted_explore.core.cpu_pin import PIN_SWITCH, VARIABLES, cpu_model

    t0, rows = time.time(), {}
    for name, extra in SETTINGS.items():
        env = {k: v for k, v in os.environ.items() if k not in VARIABLES and k != PIN_SWITCH}
        env.update(extra)
        env[PIN_SWITCH] = name.split(",")[0].removeprefix("pin ") if name.startswith("pin ") else "off"
        done = subprocess.run([sys.executable, "-c", PROBE], env=env, capture_output=True, text=True, check=True)
        rows[name] = json.loads(done.stdout.strip().splitlines()[-1])
    keys = list(next(iter(rows.values())))
    lines = [f"CPU: {cpu_model()}", "", "| setting | " + " | ".join(keys) + " |", "|---" * (len(keys) + 1) + "|"]
    lines += [f"| {n} | " + " | ".join(r[k] for k in keys) + " |" for n, r in rows.items()]
    text = "\n".join(lines)
    print(text)
    if args.out:
        from prompted_explore.core.run_environment import write_meta

        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "code_paths.md").write_text(text + "\n")
        write_meta(args.out, "python experiments/diagnostics/code_paths.py " + " ".join(sys.argv[1:]),
                   Path(__file__).parent, wall_time_s=round(time.time() - t0, 1), results=rows)


if __name__ == "__main__":
    main()
