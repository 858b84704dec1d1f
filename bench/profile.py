"""Where generation time goes: reads `perf script -F ip,sym` (dwarf call chains with inlined
frames) of bench/profile.sh's runs and sorts every sample taken inside `Generator::run` into a
phase by the innermost frame that names one (inlined frames count, so a random draw inlined into
crossover is a random draw). Prints one line per phase: share of samples and milliseconds per run.
Usage: perf script -F ip,sym | python3 bench/profile.py RUN_MS"""
import re
import sys

# Innermost frame outwards, the first frame that names a phase decides. Memory frames (copies,
# vector growth, page faults) are remembered and decide for the duplicate check's store and the
# generation loop, while a draw or operator keeps its own copies (crossover is a copy).
RANDOM = re.compile(r"rand_chacha|rand_core|rand_xoshiro|[Xx]oshiro|SplitMix|ppv_lite86|distributions::uniform|^(next_u64|next_u32|gen_index) \(inlined\)|\brand::|accepted::(index|shuffle)|^(index|shuffle|draw_u32|unit|uniform|Stream\w*) \(inlined\)|\brng::")
EVALUATION = re.compile(r"eigengait_core::fuzzy|^(judge|tile_distances|lane_max|distance|boxes_holding|normalise)\b")
OPERATORS = re.compile(r"ga::Ga>?::(breed|draw_initial|pairs)|ga::breed::|direct::(Direct|Draw)>?::propose|direct::Proposals|^(breed|draw_initial|propose_centre|propose_point|cross|pairs|propose)\b")
MEMORY = re.compile(r"mem(cpy|move|set)|realloc|malloc|_int_|finish_grow|page_fault|clear_page|append_elements|spec_extend|raw_vec|do_anonymous|mem_cgroup|rmqueue|alloc_pages")
DUPLICATE = re.compile(r"accepted::(key|Accepted>?::(insert|known))|hashbrown|^(key|known|insert) \(inlined\)")
ORDER = ["evaluation", "duplicate check", "random numbers", "operators", "memory", "bookkeeping"]


def phase(groups):
    """groups: the sample's frames grouped by address, innermost first (within a group, one
    instruction's inline chain, innermost first). The innermost frame that names a phase
    decides, so that a draw or an operator inlined into a loop named after the evaluation
    (the samplers' loops compiled per kernel, `fuzzy::Job`) is charged to itself."""
    memory = False
    for group in groups:
        for f in group:
            for name, rx in (("random numbers", RANDOM), ("operators", OPERATORS), ("evaluation", EVALUATION)):
                if rx.search(f):
                    return name
            if MEMORY.search(f):
                memory = True
            if DUPLICATE.search(f):
                return "memory" if memory else "duplicate check"
    return "memory" if memory else "bookkeeping"


def samples(lines):
    """Yields each sample's frames grouped by instruction address, innermost first."""
    groups = []
    for line in lines:
        if not line.strip():
            if groups:
                yield groups
            groups = []
        elif line.startswith((" ", "\t")):
            parts = line.strip().split(None, 1)
            ip, sym = parts[0], parts[1] if len(parts) > 1 else ""
            if groups and groups[-1][0] == ip:
                groups[-1][1].append(sym)
            else:
                groups.append((ip, [sym]))
    if groups:
        yield groups


def main():
    run_ms = float(sys.argv[1])
    counts = {p: 0 for p in ORDER}
    for groups in samples(sys.stdin):
        frames = [f for _, g in groups for f in g]
        if not any("Generator>::run" in f or "Generator::run" in f for f in frames):
            continue
        counts[phase([g for _, g in groups])] += 1
    total = sum(counts.values()) or 1
    for p in ORDER:
        print(f"{p}\t{counts[p] / total:.3f}\t{counts[p] / total * run_ms:.2f}")
    print(f"samples\t{total}")


main()
