# The part of toptrace's bash completion that is the same for every build (cmake/completion.bash,
# appended by cmake/help_files.sh to the lists it made from --help, above).

# Adds the files of KIND that start with CUR: toml, mp4, png (those files and any folder), file
# (any), dir (folders).
_toptrace_add_files() {
  local cur="$1" kind="$2"
  compopt -o filenames 2>/dev/null
  case "$kind" in
    dir) mapfile -t -O "${#COMPREPLY[@]}" COMPREPLY < <(compgen -d -- "$cur") ;;
    file) mapfile -t -O "${#COMPREPLY[@]}" COMPREPLY < <(compgen -f -- "$cur") ;;
    *)
      mapfile -t -O "${#COMPREPLY[@]}" COMPREPLY < <(compgen -d -- "$cur")
      mapfile -t -O "${#COMPREPLY[@]}" COMPREPLY < <(compgen -f -X "!*.$kind" -- "$cur")
      ;;
  esac
}

_toptrace_add_words() {  # WORDS CUR
  mapfile -t -O "${#COMPREPLY[@]}" COMPREPLY < <(compgen -W "$1" -- "$2")
}

_toptrace() {
  local cur="${COMP_WORDS[COMP_CWORD]}" prev="${COMP_WORDS[COMP_CWORD - 1]}"
  COMPREPLY=()
  local command="" i
  for ((i = 1; i < COMP_CWORD; i++)); do  # the command: the first word that is not a flag
    case "${COMP_WORDS[i]}" in
      -*) ;;
      *) command="${COMP_WORDS[i]}" && break ;;
    esac
  done
  if [ -z "$command" ]; then
    if [[ "$cur" == -* ]]; then
      _toptrace_add_words "$_toptrace_root_flags" "$cur"
    else
      _toptrace_add_words "$_toptrace_commands" "$cur"
    fi
    return 0
  fi
  local var="${command//-/_}"
  local flags="_toptrace_${var}_flags" arguments="_toptrace_${var}_arguments"
  [ -n "${!flags+set}" ] || return 0  # not a command of toptrace
  if [[ "$prev" == -* ]]; then  # the value of a flag that takes one
    local value="_toptrace_${var}_value${prev//-/_}"
    local values="_toptrace_${var}_values${prev//-/_}"
    case "${!value:-}" in
      values) _toptrace_add_words "${!values}" "$cur" && return 0 ;;
      dir | file) _toptrace_add_files "$cur" "${!value}" && return 0 ;;
      any) return 0 ;;
    esac
  fi
  if [[ "$cur" == -* ]]; then
    _toptrace_add_words "${!flags}" "$cur"
  elif [ -n "${!arguments}" ]; then
    _toptrace_add_files "$cur" "${!arguments}"
  fi
  return 0
}
complete -F _toptrace toptrace
