#!/usr/bin/env python3
"""Static ARM cost estimate of the NEON kernels and of a 640x480 frame (no board needed).

Method (bench/arm_cost/frame_driver.cpp runs the frame between marker calls):
  1. qemu-aarch64 -cpu cortex-a72 -d in_asm,exec,nochain runs the aarch64 build's driver: every translation
     block (straight-line code ending at a branch) executed between the markers, and how often.
     Their sum is the dynamic instruction count per frame.
  2. llvm-mca costs each block on Cortex-A72 (-mcpu=cortex-a72: LLVM's Cortex-A57 model, which
     LLVM uses for the A72) and Cortex-A76 (-mcpu=neoverse-n1: LLVM has no A76 model of its own;
     the Neoverse N1 is the A76's core), as the steady-state cycles per execution of the block
     repeated (100 iterations; calls costed as plain branches). Frame cycles = sum over blocks
     of executions x cycles. Not modelled: caches and memory bandwidth (llvm-mca assumes L1
     hits), branch mispredictions, overlap between consecutive blocks.
  3. Each block is attributed to the object file its code came from (the static link's map): a
     simd/ file ending in _neon.cpp is NEON code of the kernel its name starts with, one ending in
     _scalar.cpp scalar code of that kernel (at the NEON ISA it runs only as the NEON kernels' tails
     and fallbacks, so it is added to them). The objects binding several kernels (the channel table,
     linalg) are split by the function symbol the block is in. A kernel's cycles divided by the
     outputs it produced in the same phase, counted natively (frame_driver linked with
     bench/arm_cost/count_outputs.cpp, which wraps every scalar kernel-table entry), give cycles per output.
Needs: build/release and build/aarch64 built (their static libraries), qemu-aarch64,
aarch64-linux-gnu-g++/objdump, llvm-mca (llvm-mca-19 when installed, else Debian's llvm-mca).
Usage: bench/arm_cost.py [--arith reference|portable|both] [--work DIR] [--out FILE.md]
"""
import argparse
import bisect
import collections
import os
import re
import shutil
import subprocess
import sys
import threading

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CPUS = [("Cortex-A72", "cortex-a72", 1.5), ("Cortex-A76", "neoverse-n1", 2.4)]  # name, llvm-mca cpu, GHz
PHASES = {1: "pyramid (AcfInria)", 2: "pyramid + cascade + NMS (AcfInria detect)",
          3: "upper-body d detect + one pose classification"}
# Kernel (its simd/ files' name without the _<isa>.cpp suffix, or the function family of a shared
# object) -> the count_outputs.cpp key of its outputs, the phase it is costed in, and the unit.
KERNELS = collections.OrderedDict([
    ("luv", ("luv", 2, "pixel")), ("conv_tri", ("conv_tri", 2, "pixel")),
    ("grad_mag", ("grad_mag", 2, "pixel")), ("grad_mag_norm", ("grad_mag_norm", 2, "pixel")),
    ("grad_hist", ("grad_hist", 2, "pixel")), ("aggregate", ("aggregate", 2, "cell")),
    ("resample", ("resample", 2, "sample")), ("cascade_packed", ("cascade_depth2", 2, "tree")),
    ("gray", ("gray", 3, "pixel")), ("lbp", ("lbp", 3, "pixel")),
    ("linalg_dot", ("linalg_dot", 3, "mul-add")), ("linalg_matvec", ("linalg_matvec", 3, "mul-add")),
    ("multiply", ("multiply", 2, "pixel")),
])
# The objects that bind several kernels' templates: the kernel of a function in them comes from
# its qualified name (first rule that matches; the family namespaces of simd/channels/*_vector.h).
SHARED_OBJECTS = {
    "channel_table": [(r"::color_vector::.*gray", "gray"), (r"::color_vector::", "luv"),
                      (r"::grad_mag_norm_vector::", "grad_mag_norm"), (r"::grad_mag_vector::", "grad_mag"),
                      (r"::grad_hist_vector::", "grad_hist"), (r"::lbp_vector::", "lbp"),
                      (r"::aggregate_vector::.*multiply$", "multiply"), (r"::aggregate_vector::", "aggregate"),
                      (r"::approx_vector::", "approx"), (r"resample_smooth", "resample_smooth")],
    "linalg": [(r"::matvec\b", "linalg_matvec"), (r"::dot\b", "linalg_dot")],
}


def run(cmd, **kw):
    return subprocess.run(cmd, check=True, text=True, capture_output=True, **kw).stdout


def mca_tool():
    for t in ("llvm-mca-19", "llvm-mca"):
        if shutil.which(t):
            return t
    sys.exit("llvm-mca not found")


def build(work):
    src = [os.path.join(ROOT, "bench/arm_cost/frame_driver.cpp")]
    libs = lambda b: [os.path.join(ROOT, b, p) for p in
                      ("engine/libubd_engine.a", "simd/libubd_simd.a", "platform/libubd_platform.a")]
    for b in ("build/release", "build/aarch64"):
        for lib in libs(b):
            if not os.path.exists(lib):
                sys.exit(f"{lib} missing: build the {b.split('/')[1]} preset first")
    flags = ["-O2", "-std=c++17", "-I" + ROOT, f'-DUBD_SOURCE_DIR="{ROOT}"']
    counting = os.path.join(ROOT, "bench/arm_cost/count_outputs.cpp")
    names = re.findall(r"(?:WRAP\(|__wrap_)(_Z\w+)", open(counting).read())
    wraps = ["-Wl,--wrap=" + m for m in sorted(set(names))]
    native = os.path.join(work, "count_driver")
    run(["g++"] + flags + src + [counting] + libs("build/release") + wraps + ["-o", native])
    arm = os.path.join(work, "driver_a64")
    run(["aarch64-linux-gnu-g++"] + flags + ["-static"] + src + libs("build/aarch64") +
        ["-Wl,-Map=" + arm + ".map", "-o", arm])
    return native, arm


def native_counts(native, arith):
    counts = collections.defaultdict(dict)
    for line in run([native, ROOT, "scalar", arith]).splitlines():
        m = re.match(r"count (\d) (.+) (\d+)$", line)
        if m:
            counts[int(m.group(1))][m.group(2)] = float(m.group(3))
    return counts


def qemu_profile(arm, arith, work):
    """{phase: {tb_pc: executions}}, {tb_pc: [instruction addresses]}."""
    symbols = {}
    for line in run(["aarch64-linux-gnu-nm", arm]).splitlines():
        parts = line.split()
        if len(parts) == 3:
            symbols[parts[2]] = int(parts[0], 16)
    begin, end = symbols["arm_cost_phase_begin"], symbols["arm_cost_phase_end"]
    fifo = os.path.join(work, "qemu.fifo")
    if os.path.exists(fifo):
        os.remove(fifo)
    os.mkfifo(fifo)
    # -cpu cortex-a72: no SVE, so glibc's ifuncs pick the routines an A72/A76 runs.
    proc = subprocess.Popen(["qemu-aarch64", "-cpu", "cortex-a72", "-d", "in_asm,exec,nochain", "-D", fifo, arm, ROOT,
                             "neon", arith],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    out = {}
    threading.Thread(target=lambda: out.setdefault("stdout", proc.communicate()), daemon=True).start()
    executions = {p: collections.Counter() for p in PHASES}
    blocks, current, phase, seen = {}, None, 0, 0
    with open(fifo, "r", errors="replace") as log:
        for line in log:
            c = line[:1]
            if c == "T":  # Trace 0: host [flags/pc/...] symbol
                pc = int(line.split("/", 2)[1], 16)
                if pc == begin:
                    seen += 1
                    phase = seen
                elif pc == end:
                    phase = 0
                elif phase:
                    executions[phase][pc] += 1
            elif c == "0":  # 0x00401e84:  d280001d  movz ...
                addr = int(line[2:line.index(":")], 16)
                if current is None:
                    current = addr
                    blocks[current] = []
                blocks[current].append(addr)
            elif c == "I":  # IN: symbol (a new block follows)
                current = None
    proc.wait()
    os.remove(fifo)
    if proc.returncode != 0 or seen != 3:
        sys.exit(f"qemu run failed (rc {proc.returncode}, {seen} phases)")
    return executions, blocks


def objects_by_address(map_path):
    """[(start, end, object)] of every .text input section of the static link."""
    ranges, name = [], None
    for line in open(map_path, errors="replace"):
        m = re.match(r"^ (\.text\S*)\s*(0x[0-9a-f]+)?\s*(0x[0-9a-f]+)?\s*(.*)$", line)
        if m:
            name = m.group(1)
            if m.group(2) and m.group(3):
                ranges.append((int(m.group(2), 16), int(m.group(2), 16) + int(m.group(3), 16), m.group(4)))
                name = None
            continue
        m = re.match(r"^\s+(0x[0-9a-f]+)\s+(0x[0-9a-f]+)\s+(\S.*)$", line)
        if name and m:
            ranges.append((int(m.group(1), 16), int(m.group(1), 16) + int(m.group(2), 16), m.group(3)))
        name = None
    ranges.sort()
    return ranges


def entries_from(sorted_entries, pc):
    """How many of the entries (sorted by their first field, an address) start at or below pc."""
    return bisect.bisect_right(sorted_entries, pc, key=lambda e: e[0])


def owner(ranges, pc):
    lo = entries_from(ranges, pc)
    if lo and ranges[lo - 1][0] <= pc < ranges[lo - 1][1]:
        obj = ranges[lo - 1][2]
        m = re.search(r"libubd_(\w+)\.a\((\w+)\.cpp\.o\)", obj)
        if m:
            return m.group(1) + " " + m.group(2)
        return "libc/libstdc++"
    return "other"


def instruction_text(arm):
    text = {}
    for line in run(["aarch64-linux-gnu-objdump", "-d", "--no-show-raw-insn", arm]).splitlines():
        m = re.match(r"^\s+([0-9a-f]+):\s+(.*)$", line)
        if m:
            text[int(m.group(1), 16)] = m.group(2).split("//")[0].strip()
    return text


def sanitize(ins):
    ins = re.sub(r"\s+[0-9a-f]+ <[^>]*>$", " .", ins)  # branch / adr / literal targets
    ins = re.sub(r",\s*[0-9a-f]+ <[^>]*>$", ", .", ins)
    if re.match(r"^bl\s", ins):
        return "b ."
    if re.match(r"^blr\s", ins):
        return "br " + ins.split()[1]
    return ins


def mca_cycles(pcs, blocks, text, cpu, work):
    path = os.path.join(work, f"blocks_{cpu}.s")
    with open(path, "w") as f:
        for pc in pcs:
            f.write(f"# LLVM-MCA-BEGIN b{pc:x}\n")
            for a in blocks[pc]:
                f.write(sanitize(text.get(a, "nop")) + "\n")
            f.write(f"# LLVM-MCA-END b{pc:x}\n")
    out = subprocess.run([mca_tool(), "-mtriple=aarch64-linux-gnu", f"-mcpu={cpu}", "-iterations=100",
                          "-instruction-info=false", "-resource-pressure=false", path],
                         text=True, capture_output=True)
    cycles, name = {}, None
    for line in out.stdout.splitlines():
        m = re.match(r"\[\d+\] Code Region - b([0-9a-f]+)", line)
        if m:
            name = int(m.group(1), 16)
        m = re.match(r"Total Cycles:\s+(\d+)", line)
        if m and name is not None:
            cycles[name] = int(m.group(1)) / 100.0
            name = None
    missing = [pc for pc in pcs if pc not in cycles]
    if missing:
        sys.exit(f"llvm-mca gave no result for {len(missing)} blocks ({cpu}): {out.stderr[:400]}")
    return cycles


def estimate(arith, work):
    native, arm = build(work)
    counts = native_counts(native, arith)
    executions, blocks = qemu_profile(arm, arith, work)
    ranges = objects_by_address(arm + ".map")
    text = instruction_text(arm)
    functions = function_symbols(arm)
    objects = isa_objects()
    pcs = sorted(set(pc for p in executions for pc in executions[p]))
    cycles = {cpu: mca_cycles(pcs, blocks, text, cpu, work) for _, cpu, _ in CPUS}

    def where(pc):
        w = owner(ranges, pc)
        if not w.startswith("simd "):
            return w
        return kernel_of(objects, w[5:], function_at(functions, pc))

    result = {"counts": counts, "phases": {}}
    for p in PHASES:
        per_owner = collections.defaultdict(lambda: collections.Counter())
        insns = 0
        for pc, n in executions[p].items():
            o = where(pc)
            insns += n * len(blocks[pc])
            per_owner[o]["insns"] += n * len(blocks[pc])
            for _, cpu, _ in CPUS:
                per_owner[o][cpu] += n * cycles[cpu][pc]
        result["phases"][p] = {"insns": insns, "owners": per_owner}
    return result


def function_symbols(arm):
    """Sorted (address, demangled name) of every function symbol."""
    out = []
    for line in run(["aarch64-linux-gnu-nm", "-C", "-n", "--defined-only", arm]).splitlines():
        parts = line.split(" ", 2)
        if len(parts) == 3 and parts[1] in "tTwW":
            out.append((int(parts[0], 16), parts[2]))
    return out


def function_at(functions, pc):
    lo = entries_from(functions, pc)
    return functions[lo - 1][1] if lo else ""


def qualified_name(function):
    """The demangled name without its template arguments and parameters (which name other
    families' types): 'void ubd::color_vector::luv<...>(...)' -> 'void ubd::color_vector::luv'."""
    name = function.replace("(anonymous namespace)", "anon")
    return re.split(r"[<(]", name, 1)[0]


def isa_objects():
    """{object basename: (kernel stem, 'neon' or 'scalar')} of the simd/ files named <stem>_neon.cpp
    or <stem>_scalar.cpp. libubd_simd.a names its members by basename only, so a basename in two
    folders could not be told apart in the link map."""
    found = {}
    for folder, _, files in os.walk(os.path.join(ROOT, "simd")):
        for f in files:
            m = re.match(r"^(\w+?)_(neon|scalar)\.cpp$", f)
            if not m:
                continue
            if f[:-4] in found:
                sys.exit(f"simd/ has two files named {f}: the link map cannot tell their code apart")
            found[f[:-4]] = (m.group(1), m.group(2))
    return found


def kernel_of(objects, base, function):
    """'simd/neon K', 'simd/scalar K' or 'simd BASE' for a code block of the simd/ object BASE.cpp."""
    if base not in objects:
        return "simd " + base
    stem, isa = objects[base]
    if stem in SHARED_OBJECTS:
        name = qualified_name(function)
        kernel = next((k for rule, k in SHARED_OBJECTS[stem] if re.search(rule, name)), stem + " (other)")
    else:
        kernel = stem
    return f"simd/{isa} {kernel}"


def report(results):
    lines = []
    for arith, r in results.items():
        lines.append(f"\n#### `--arith {arith}` (ESTIMATES: llvm-mca on qemu block counts, see bench/arm_cost.py)\n")
        lines.append("| NEON kernel | unit | outputs / frame | " +
                     " | ".join(f"{n} cycles / output" for n, _, _ in CPUS) + " |")
        lines.append("|---|---|---|" + "---|" * len(CPUS))
        not_run = []
        for k, (key, phase, unit) in KERNELS.items():
            outputs = r["counts"][phase].get(key, 0)
            owners = r["phases"][phase]["owners"]
            if not outputs or ("simd/neon " + k) not in owners:
                not_run.append(k)
                continue
            # At the NEON ISA, scalar kernel code runs only as NEON kernels' tails and fallbacks
            # (narrow planes, leftover cascade lanes): the kernel of the same name's.
            o = collections.Counter(owners["simd/neon " + k])
            o.update(owners.get("simd/scalar " + k, {}))
            cells = " | ".join(f"{o[cpu] / outputs:.2f}" for _, cpu, _ in CPUS)
            lines.append(f"| {k} | {unit} | {outputs:,.0f} | {cells} |")
        if not_run:
            lines.append(f"\nNot run by the frame's phase (no outputs or no NEON code executed): {', '.join(not_run)}.")
        lines.append("")
        lines.append("| per 640x480 frame | dynamic instructions (qemu) | " +
                     " | ".join(f"{n} Mcycles (ms at {ghz} GHz)" for n, _, ghz in CPUS) + " |")
        lines.append("|---|---|" + "---|" * len(CPUS))
        for p, name in PHASES.items():
            ph = r["phases"][p]
            tot = {cpu: sum(o[cpu] for o in ph["owners"].values()) for _, cpu, _ in CPUS}
            cells = " | ".join(f"{tot[cpu] / 1e6:.1f} ({tot[cpu] / (ghz * 1e6):.1f} ms)" for _, cpu, ghz in CPUS)
            lines.append(f"| {name} | {ph['insns'] / 1e6:.1f} M | {cells} |")
        ph = r["phases"][2]
        tot = sum(o[CPUS[0][1]] for o in ph["owners"].values())
        lines.append("\nWhere the AcfInria frame's " + CPUS[0][0] + " cycles go: " + ", ".join(
            f"{name} {100 * o[CPUS[0][1]] / tot:.1f}%" for name, o in
            sorted(ph["owners"].items(), key=lambda kv: -kv[1][CPUS[0][1]])[:10]) + ".")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--arith", default="reference", choices=["reference", "portable", "both"])
    ap.add_argument("--work", default="/tmp/ubd_arm_cost")
    ap.add_argument("--out", default="")
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    ariths = ["reference", "portable"] if a.arith == "both" else [a.arith]
    results = collections.OrderedDict((ar, estimate(ar, a.work)) for ar in ariths)
    md = report(results)
    print(md)
    if a.out:
        open(a.out, "w").write(md)


if __name__ == "__main__":
    main()
