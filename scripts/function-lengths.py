#!/usr/bin/env python3
"""Lists the functions and methods of the library, the backends, the program and the Python module
longer than --smell lines (default 80), and fails when one is longer than --max (default 120):
the project's rule that a function reads in one screen. A brace scanner, not a parser: a
function is a brace block whose head ends in a parameter list (and qualifiers), outside any
other function; lambdas and blocks inside a function count towards it."""
import argparse
import re
import subprocess
import sys

GLOBS = ['lib/*.cpp', 'lib/*.hpp', 'exact/*.cpp', 'exact/*.hpp', 'sampled/*.cpp', 'sampled/*.hpp',
         'examples/regrasp/*.cpp', 'examples/regrasp/*.hpp', 'examples/python/*.cpp']
HEAD = re.compile(r'\)\s*(const|override|final|noexcept|->[^{]*|:[^{]*)*\s*$', re.S)
CONTROL = re.compile(r'^(if|for|while|switch|catch|do|else)\b')


def code_of(line):
    line = re.sub(r'"(\\.|[^"\\])*"', '""', line)
    line = re.sub(r"'(\\.|[^'\\])'", "''", line)
    return line.split('//')[0]


def functions(path):
    stack, pending = [], ''
    for number, line in enumerate(open(path, encoding='utf-8').read().split('\n'), 1):
        for ch in code_of(line):
            if ch == '{':
                head = pending.strip()
                last = head.split('\n')[-1].strip()
                inside = any(kind == 'function' for kind, _, _ in stack)
                kind = 'function' if not inside and HEAD.search(head) and not CONTROL.match(last) else 'block'
                stack.append((kind, number, re.sub(r'\s+', ' ', head)[-100:]))
                pending = ''
            elif ch == '}':
                if stack:
                    kind, start, head = stack.pop()
                    if kind == 'function':
                        yield number - start + 1, start, head
                pending = ''
            elif ch == ';':
                pending = ''
            else:
                pending += ch
        pending += '\n'


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument('--smell', type=int, default=80)
    parser.add_argument('--max', type=int, default=120)
    args = parser.parse_args()
    files = subprocess.run(['git', 'ls-files', *GLOBS], capture_output=True, text=True, check=True).stdout.split()
    found = sorted(((n, f, s, h) for f in files for n, s, h in functions(f)), reverse=True)
    long = [x for x in found if x[0] > args.smell]
    for n, f, s, h in long:
        print(f'{n:4d} {f}:{s} {h[-70:]}')
    over = sum(1 for x in long if x[0] > args.max)
    print(f'function-lengths: {len(found)} functions, {len(long)} over {args.smell} lines, {over} over {args.max}')
    return 1 if over else 0


if __name__ == '__main__':
    sys.exit(main())
