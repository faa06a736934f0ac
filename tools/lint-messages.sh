#!/usr/bin/env bash
# tools/lint-messages.sh — no code branches on the text of a message (run by ctest as lint.messages).
# Messages are for people; code compares error codes (Errc, WarnCode) and verdict fields instead.
# C++: a search inside an error()/message/warning string; JS: a regex or search on a message.
# Exits 1 and prints each offending line.
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
cpp='(error\(\)|\.message|\bmsg|\bmessage|\bwarning|\bwhat|\bw)[[:space:]]*\.[[:space:]]*(find|rfind|compare|find_first_of|starts_with|ends_with)[[:space:]]*\('
js='(\.message|\.error|\.detail|\.headline)\)?[[:space:]]*\.(replace|match|startsWith|endsWith|includes|indexOf|search|split)\('
hits="$(grep -rnE "$cpp" src --include='*.cpp' --include='*.hpp'; grep -rnE "$js" web/js --include='*.js')"
if [ -n "$hits" ]; then
  echo "code that branches on (or cuts) the text of a message:" >&2
  echo "$hits" >&2
  exit 1
fi
echo "lint-messages: no code reads the text of a message"
