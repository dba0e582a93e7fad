#!/bin/sh
# Proves the symbol isolation of tiplab_sundials: its dynamic symbol table must neither define
# nor import any SUNDIALS name (those would bind to, or be bound by, the old SUNDIALS copy that
# libSimTKmath exports), and it must define the tiplab::sundials API.
# Usage: check_exports.sh path/to/libtiplab_sundials.so
set -eu
lib="$1"
pattern='^(N_V|Dense|dense|Band|band|BandG|CVode|CVDiag|CVBand|CVBBD|IDA|SUN|sun|SUNDIALS|newVec|newDense|destroy)'
defined=$(nm -D --defined-only "$lib" | awk '{print $NF}')
undefined=$(nm -D --undefined-only "$lib" | awk '{print $NF}')
bad_defined=$(printf '%s\n' "$defined" | grep -E "$pattern" || true)
bad_undefined=$(printf '%s\n' "$undefined" | grep -E "$pattern" || true)
status=0
if [ -n "$bad_defined" ]; then
  echo "FAIL: $lib exports SUNDIALS symbols:"; printf '%s\n' "$bad_defined"; status=1
fi
if [ -n "$bad_undefined" ]; then
  echo "FAIL: $lib imports SUNDIALS symbols:"; printf '%s\n' "$bad_undefined"; status=1
fi
for api in 'tiplab::sundials::CvodeBdf::AdvanceTo' 'tiplab::sundials::IdaDae::AdvanceTo'; do
  if ! printf '%s\n' "$defined" | c++filt | grep -qF "$api"; then
    echo "FAIL: $lib does not export $api"; status=1
  fi
done
count=$(printf '%s\n' "$defined" | grep -c . || true)
[ "$status" -eq 0 ] && echo "OK: $lib defines $count dynamic symbols, none from SUNDIALS"
exit "$status"
