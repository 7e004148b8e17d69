#!/usr/bin/env python3
"""Writes large bond-graph models for measuring the compiler's passes.

Usage: make_chain_model.py N OUT.bgm
       make_chain_model.py --tree DEPTH FOLDER

The first form writes N mass-spring-damper cells in a chain (2 states a cell).

Each cell is a mass with drag on a 1-junction, then a spring and a damper on a 0-junction that
joins it to the next cell; a force drives the first mass. The `info` timings in
docs/testing.md (Model size) use it.
"""
import sys


def port(name, direction):
    return (f'      <port name="{name}" kind="power" direction="{direction}" side="left"'
            f' offset="0.5"/>\n')


def write_tree(depth, folder):
    """FOLDER/tree.bgm: a binary tree of word-model instances, 2^DEPTH oscillators at the leaves.

    FOLDER/library/T0.bgc is one mass-spring-damper behind a power port; Tk.bgc holds two
    instances of T(k-1) behind a 0-junction.
    """
    import os
    lib = os.path.join(folder, "library")
    os.makedirs(lib, exist_ok=True)
    drive = '  <port name="drive" kind="power" direction="in" side="left" offset="0.5"/>\n'
    inner = ('    <port name="drive" kind="power" direction="in" side="left" offset="0.5"'
             ' x="0" y="0"/>\n')
    with open(os.path.join(lib, "T0.bgc"), "w", encoding="utf-8") as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n'
                '<component-definition version="1" name="T0">\n' + drive + '  <document>\n'
                '    <parameter name="m" value="1" units="kg"/>\n' + inner +
                '    <component name="J" kind="1" x="0" y="0">\n' +
                port("a", "in") + port("m", "out") + port("k", "out") + port("b", "out") +
                '    </component>\n'
                '    <component name="Mass" kind="I" x="0" y="0">'
                '<property name="f" value="p/m"/></component>\n'
                '    <component name="Spring" kind="C" x="0" y="0">'
                '<property name="e" value="100*q"/></component>\n'
                '    <component name="Damper" kind="R" x="0" y="0">'
                '<property name="e" value="f"/></component>\n'
                '    <bond from="drive" to="J.a"/>\n    <bond from="J.m" to="Mass.p"/>\n'
                '    <bond from="J.k" to="Spring.p"/>\n    <bond from="J.b" to="Damper.p"/>\n'
                '  </document>\n</component-definition>\n')
    word = ('    <component name="{0}" kind="word" x="0" y="0" ref="T{1}">\n'
            '      <port name="drive" kind="power" direction="in" side="left" offset="0.5"/>\n'
            '    </component>\n')
    for k in range(1, depth + 1):
        with open(os.path.join(lib, f"T{k}.bgc"), "w", encoding="utf-8") as f:
            f.write('<?xml version="1.0" encoding="UTF-8"?>\n'
                    f'<component-definition version="1" name="T{k}">\n' + drive +
                    '  <document>\n' + inner +
                    '    <component name="Z" kind="0" x="0" y="0">\n' +
                    port("in", "in") + port("a", "out") + port("b", "out") +
                    '    </component>\n' + word.format("A", k - 1) + word.format("B", k - 1) +
                    '    <bond from="drive" to="Z.in"/>\n    <bond from="Z.a" to="A.drive"/>\n'
                    '    <bond from="Z.b" to="B.drive"/>\n  </document>\n'
                    '</component-definition>\n')
    with open(os.path.join(folder, "tree.bgm"), "w", encoding="utf-8") as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n'
                f'<bondgraph version="1" name="tree{depth}">\n'
                '  <library path="library"/>\n'
                '  <run end="0.1" interval="0.01" max-step="0.01"/>\n  <document>\n'
                '    <component name="Drive" kind="SE" x="0" y="0">'
                '<property name="e" value="sin(t)"/></component>\n' +
                word.format("Root", depth) +
                '    <bond from="Drive.p" to="Root.drive"/>\n  </document>\n</bondgraph>\n')


def main():
    if len(sys.argv) == 4 and sys.argv[1] == "--tree":
        write_tree(int(sys.argv[2]), sys.argv[3])
        return
    if len(sys.argv) != 3:
        sys.exit("usage: make_chain_model.py N OUT.bgm")
    n = int(sys.argv[1])
    out = ['<?xml version="1.0" encoding="UTF-8"?>\n',
           f'<bondgraph version="1" name="chain{n}">\n',
           '  <run end="0.1" interval="0.01" max-step="0.01"/>\n',
           '  <parameter name="m" value="1.5" units="kg"/>\n',
           '  <parameter name="k" value="40" units="N/m"/>\n',
           '  <parameter name="b" value="0.4" units="N s/m"/>\n',
           '  <parameter name="drag" value="0.05" units="N s/m"/>\n',
           '  <document>\n',
           '    <component name="Drive" kind="SE" x="0" y="0">\n',
           '      <property name="e" value="sin(t)"/>\n',
           '    </component>\n']
    bonds = []
    previous = "Drive.p"
    for i in range(n):
        last = i + 1 == n
        out.append(f'    <component name="M{i}" kind="1" x="0" y="0">\n')
        out += [port("in", "in"), port("inertia", "out"), port("drag", "out"), port("out", "out")]
        out.append('    </component>\n')
        out.append(f'    <component name="I{i}" kind="I" x="0" y="0">'
                   '<property name="f" value="p/m"/></component>\n')
        out.append(f'    <component name="D{i}" kind="R" x="0" y="0">'
                   '<property name="e" value="drag*f"/></component>\n')
        out.append(f'    <component name="S{i}" kind="0" x="0" y="0">\n')
        out += [port("in", "in"), port("spring", "out"), port("damper", "out")]
        if not last:
            out.append(port("out", "out"))
        out.append('    </component>\n')
        out.append(f'    <component name="K{i}" kind="C" x="0" y="0">'
                   '<property name="e" value="k*q"/></component>\n')
        out.append(f'    <component name="B{i}" kind="R" x="0" y="0">'
                   '<property name="e" value="b*f"/></component>\n')
        bonds += [(previous, f"M{i}.in"), (f"M{i}.inertia", f"I{i}.p"),
                  (f"M{i}.drag", f"D{i}.p"), (f"M{i}.out", f"S{i}.in"),
                  (f"S{i}.spring", f"K{i}.p"), (f"S{i}.damper", f"B{i}.p")]
        previous = f"S{i}.out"
    out += [f'    <bond from="{a}" to="{b}"/>\n' for a, b in bonds]
    out.append('  </document>\n  <output name="x0" expression="K0.q"/>\n</bondgraph>\n')
    with open(sys.argv[2], "w", encoding="utf-8") as f:
        f.write("".join(out))


if __name__ == "__main__":
    main()
