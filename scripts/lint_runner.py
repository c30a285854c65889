#!/usr/bin/env python3
"""Runs clang-tidy over a compile database in parallel, skipping translation units already
found clean with the same inputs (scripts/lint calls it).

A unit is clean when clang-tidy reports no warning and no error for it. Its key hashes what
decides the findings: the clang-tidy version, .clang-tidy, the unit's compile command and its
preprocessed text (every header it includes, with their paths, the checkout's root written as
'.'), so a change to any header re-lints every unit that includes it, and a clean clone
elsewhere on the machine reuses the keys. Only clean units are remembered: a unit with a
finding is linted again each time.

usage: lint_runner.py DB ROOT CACHE_DIR JOBS LOG TIDY CHECKS [REGEX...]
CHECKS: a clang-tidy --checks value that narrows .clang-tidy's list, or '' for all of it.
"""
import concurrent.futures as cf
import hashlib
import json
import os
import re
import shlex
import subprocess
import sys


def preprocess_command(entry):
    args = shlex.split(entry['command']) if 'command' in entry else list(entry['arguments'])
    out = []
    skip = False
    for a in args:
        if skip:
            skip = False
            continue
        if a in ('-o', '-MF', '-MT', '-MQ'):
            skip = True
            continue
        if a in ('-c', '-MD', '-MMD'):
            continue
        out.append(a)
    return out + ['-E', '-w']


def unit_key(entry, root, salt):
    cmd = preprocess_command(entry)
    pre = subprocess.run(cmd, cwd=entry['directory'], capture_output=True, check=False)
    if pre.returncode != 0:
        return None  # clang-tidy will report why
    text = pre.stdout.replace(root.encode(), b'.')
    h = hashlib.sha256(salt)
    h.update(' '.join(cmd).replace(root, '.').encode())
    h.update(text)
    return h.hexdigest()


FINDING = re.compile(r'^(\S+:\d+:\d+: )?(warning|error): ', re.M)
ANSI = re.compile(r'\x1b\[[0-9;]*m')


def lint(entry, root, cache, salt, tidy_args, db_dir):
    key = unit_key(entry, root, salt)
    if key and os.path.exists(os.path.join(cache, key)):
        return entry['file'], '', True
    run = subprocess.run(tidy_args + ['-p', db_dir, '-quiet', entry['file']],
                         capture_output=True, text=True, check=False)
    output = ANSI.sub('', run.stdout + run.stderr)
    if run.returncode != 0 and not FINDING.search(output):
        # clang-tidy failed without a finding (a bad option, a crash): that is a failure too.
        output += f'\n{entry["file"]}:1:1: error: clang-tidy exited with {run.returncode} [lint]\n'
    clean = run.returncode == 0 and not FINDING.search(output)
    if clean and key:
        open(os.path.join(cache, key), 'w').close()
    return entry['file'], output, False


def main():
    db_path, root, cache, jobs, log, tidy_bin, checks = sys.argv[1:8]
    patterns = [re.compile(p) for p in sys.argv[8:]]
    tidy_args = [tidy_bin] + ([f'--checks={checks}'] if checks else [])
    db_dir = os.path.dirname(db_path)
    os.makedirs(cache, exist_ok=True)
    version = subprocess.run([tidy_bin, '--version'], capture_output=True, text=True).stdout
    salt = (version + checks + open(os.path.join(root, '.clang-tidy')).read()).encode()
    entries = {e['file']: e for e in json.load(open(db_path))}
    units = [e for f, e in sorted(entries.items())
             if not patterns or any(p.search(f) for p in patterns)]
    cached = 0
    findings = set()
    with open(log, 'w') as out, cf.ThreadPoolExecutor(int(jobs)) as pool:
        for f, output, hit in pool.map(lambda e: lint(e, root, cache, salt, tidy_args, db_dir),
                                       units):
            cached += hit
            if output:
                out.write(f'=== {f}\n{output}\n')
            findings.update(line for line in output.splitlines() if FINDING.match(line))
    print(f'clang-tidy: {len(units)} sources, {cached} unchanged since found clean, '
          f'{len(units) - cached} linted')
    if findings:
        for line in sorted(findings):
            print(line)
        counts = {}
        for line in findings:
            m = re.search(r'\[([^\]]+)\]$', line)
            name = m.group(1) if m else 'error'
            counts[name] = counts.get(name, 0) + 1
        print(f'--- clang-tidy findings per check (full log: {log})')
        for name, n in sorted(counts.items(), key=lambda kv: -kv[1]):
            print(f'{n:7d} {name}')
        return 1
    print('clang-tidy: no findings')
    return 0


if __name__ == '__main__':
    sys.exit(main())
