#!/usr/bin/env bash
# The generated man page and bash completion (cmake/man_page.cmake), as a user meets them.
#   test_cli_docs.sh COMPLETION_SCRIPT [MAN_PAGE]
# The completion is exercised as bash calls it: the script sourced, COMP_WORDS and COMP_CWORD
# set, its function called, COMPREPLY read. The man page must hold a section for every
# subcommand the completion knows (at every depth), and the options of solve.
set -uo pipefail
completion=$1
man_page=${2:-}
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# shellcheck source=/dev/null
source "$completion" || { echo "FAIL: cannot source $completion"; exit 1; }

# complete WORD... : COMPREPLY for the last word, one line
complete_words() {
  COMP_WORDS=("$@")
  COMP_CWORD=$(($# - 1))
  COMPREPLY=()
  _arcverify
  echo "${COMPREPLY[*]}"
}

expect() {  # expect WANTED WORD...
  local wanted=$1
  shift
  local got
  got=$(complete_words "$@")
  [ "$got" = "$wanted" ] || fail "'$*' completes to '$got', expected '$wanted'"
}
expect_has() {  # expect_has WANTED WORD...: WANTED among the completions
  local wanted=$1
  shift
  local got
  got=$(complete_words "$@")
  [[ " $got " == *" $wanted "* ]] || fail "'$*' completes to '$got', without '$wanted'"
}

expect solve arcverify so
expect --method arcverify solve --me
expect --methods arcverify run --meth
expect_has closed_form arcverify solve --method clo
expect closed_form,certified arcverify solve --method closed_form,cer
expect_has --jobs arcverify sweep --j
expect_has add arcverify history ""
expect_has --db arcverify history list --d
expect "" arcverify solve --nope
complete_words arcverify solve --grid "" >/dev/null  # a valued option: files, no error

# every subcommand, at every depth, from what the completion offers
subcommands=()
walk() {  # walk WORD...: the subcommands under arcverify WORD...
  local sub
  for sub in $(complete_words arcverify "$@" ""); do
    subcommands+=("${*:+$* }$sub")
    walk "$@" "$sub"
  done
}
walk
[ ${#subcommands[@]} -ge 9 ] || fail "only ${#subcommands[@]} subcommands completed: ${subcommands[*]}"

if [ -n "$man_page" ]; then
  [ -s "$man_page" ] || fail "no man page at $man_page"
  for sub in "${subcommands[@]}"; do
    name="arcverify $sub"
    grep -qF ".SS \"${name}\"" "$man_page" || fail "the man page has no section for '${name}'"
  done
  for option in --n --tf --phi --c --method --format --candidate; do
    grep -qF -- "\\-\\-${option#--}" "$man_page" || grep -qF -- "$option" "$man_page" ||
      fail "the man page does not mention $option"
  done
  grep -q '^\.TH ARCVERIFY "1"' "$man_page" || fail "the man page has no .TH ARCVERIFY 1 header"
  grep -qF 'docs/reference.md' "$man_page" || fail "the man page's SEE ALSO does not name docs/reference.md"
fi

if [ "$failures" -gt 0 ]; then
  echo "$failures failure(s)"
  exit 1
fi
echo "completion and man page: ${#subcommands[@]} subcommands, all there"
