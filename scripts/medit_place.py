"""Places a Medit mesh: every vertex rotated, scaled and shifted, then
written with a given number of significant digits (the placement tests'
copies: scripts/placement_table.py, scripts/stellar_cases.py)."""


def place(src, dst, rotations=(), shift=(0, 0, 0), scale=1.0, digits=17):
    """Writes src to dst with p -> scale * (R_k ... R_1 p) + shift, the 3x3
    matrices of `rotations` applied in order, coordinates at `digits`."""
    lines = open(src).read().split("\n")
    out, j = [], 0
    while j < len(lines):
        out.append(lines[j])
        if lines[j].strip() == "Vertices":
            n = int(lines[j + 1])
            out.append(lines[j + 1])
            for k in range(n):
                f = lines[j + 2 + k].split()
                p = [float(x) for x in f[:3]]
                for rotation in rotations:
                    p = [sum(rotation[r][c] * p[c] for c in range(3)) for r in range(3)]
                p = [p[i] * scale + shift[i] for i in range(3)]
                out.append(" ".join("%.*g" % (digits, v) for v in p) + " " + " ".join(f[3:]))
            j += 2 + n
            continue
        j += 1
    open(dst, "w").write("\n".join(out))
