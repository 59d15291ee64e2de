#!/usr/bin/env bash
# The README's C++ quick start, compiled with the command the README gives (header-only, from
# the repository root) and run; its output must be the "prints:" comment of the example.
set -euo pipefail
cd "$(dirname "$0")/.."
out=build/readme_cpp
mkdir -p "$out"
python3 - "$out" <<'PY'
import re, sys, pathlib
text = pathlib.Path("README.md").read_text()
blocks = re.findall(r"```cpp\n(.*?)```", text, re.S)
if len(blocks) != 1:
    sys.exit(f"README.md: expected one C++ example, found {len(blocks)}")
src = blocks[0]
m = re.search(r"// prints: (.*)$", src, re.M)
if not m:
    sys.exit("README.md: the C++ example has no '// prints:' comment")
cmd = re.search(r"\(`(g\+\+ [^`]*)`", text.replace("\n", " "))
if not cmd:
    sys.exit("README.md: no g++ command line before the C++ example")
out = pathlib.Path(sys.argv[1])
(out / "quick.cpp").write_text(src)
(out / "expected.txt").write_text(m.group(1).strip() + "\n")
(out / "command.txt").write_text(cmd.group(1).strip() + "\n")
PY
cmd=$(cat "$out/command.txt")
cmd=${cmd/quick.cpp/$out/quick.cpp}
echo "+ $cmd -o $out/quick"
# warnings are errors here, as for walker's own code
eval "$cmd -Wall -Wextra -Werror -o $out/quick"
"$out/quick" | tee "$out/actual.txt"
if ! diff -u "$out/expected.txt" "$out/actual.txt"; then
  echo "README.md: the C++ example prints something other than its '// prints:' comment" >&2
  exit 1
fi
