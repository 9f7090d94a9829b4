#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
# SPDX-License-Identifier: BSD-3-Clause
# Fails when a tracked C++ file (*.h, *.cxx, *.inl) is not formatted as
# .clang-format (VTK 9.1's) says; clang-format names each place. Arguments
# narrow the check to some files or folders, e.g.
#   ./scripts/check-format.sh Examples Testing
# To format instead: clang-format -i FILE...
set -euo pipefail
cd "$(dirname "$0")/.."
clang_format="${CLANG_FORMAT:-clang-format}"
if ! command -v "$clang_format" > /dev/null; then
  echo "check-format: $clang_format not found (scripts/setup-debian.sh installs it)" >&2
  exit 1
fi
files=()
while IFS= read -r -d '' file; do
  files+=("$file")
done < <(git ls-files -z -- "${@:-.}" | grep -zE '\.(h|cxx|inl)$' || true)
if [ ${#files[@]} -eq 0 ]; then
  echo "check-format: no C++ files to check"
  exit 0
fi
"$clang_format" --dry-run --Werror "${files[@]}"
echo "check-format: ${#files[@]} files formatted as .clang-format says"
