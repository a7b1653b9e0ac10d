# One parser for the scripts' options (sourced, not run). Each `--name VALUE` sets the
# shell variable `name` (dashes become underscores); each `--switch` sets its variable
# to 1. Anything else is one line on stderr and exit 2.
#   parse_options SCRIPT "name1 name2" "switch1" "$@"
parse_options() {
  local script="$1" valued=" $2 " switches=" $3 " name
  shift 3
  while [ $# -gt 0 ]; do
    name="${1#--}"
    name="${name//-/_}"
    if [ "${1:0:2}" = "--" ] && [[ "$valued" == *" $name "* ]]; then
      [ $# -ge 2 ] || { echo "$script: $1 needs a value" >&2; exit 2; }
      printf -v "$name" '%s' "$2"
      shift 2
    elif [ "${1:0:2}" = "--" ] && [[ "$switches" == *" $name "* ]]; then
      printf -v "$name" '%s' 1
      shift
    else
      echo "$script: unknown argument $1" >&2
      exit 2
    fi
  done
}
