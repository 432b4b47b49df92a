# bash completion of tmbs. The commands and options are read from tmbs's own --help, so that
# they cannot drift from the program.
_tmbs() {
  local cur prev command word
  cur="${COMP_WORDS[COMP_CWORD]}"
  prev="${COMP_WORDS[COMP_CWORD - 1]}"
  command=""
  for word in "${COMP_WORDS[@]:1:COMP_CWORD-1}"; do
    case "$word" in
      -*) ;;
      *) command="$word"; break ;;
    esac
  done
  case "$prev" in
    --config|-i|--input|--plot|-o|--output|--animate|--command)
      COMPREPLY=($(compgen -f -- "$cur"))
      return
      ;;
    # The options that take one of a fixed set: their values, not option names.
    -f|--format)
      COMPREPLY=($(compgen -W "auto text csv json" -- "$cur"))
      return
      ;;
    --actuator)
      COMPREPLY=($(compgen -W "ideal lag hydraulic" -- "$cur"))
      return
      ;;
    --control)
      COMPREPLY=($(compgen -W "decoupled decentralized" -- "$cur"))
      return
      ;;
    --feedforward)
      COMPREPLY=($(compgen -W "motion weight" -- "$cur"))
      return
      ;;
    --integrator)
      COMPREPLY=($(compgen -W "dopri5 rk4" -- "$cur"))
      return
      ;;
    --solver)
      COMPREPLY=($(compgen -W "fast faithful" -- "$cur"))
      return
      ;;
    --sweep)
      COMPREPLY=($(compgen -W "EUx EUy EUz X Y Z" -- "$cur"))
      return
      ;;
    --step|--sine)
      COMPREPLY=($(compgen -W "EUx, EUy, EUz, X, Y, Z," -- "$cur"))
      compopt -o nospace 2>/dev/null
      return
      ;;
    --columns)
      COMPREPLY=($(compgen -W "all" -- "$cur"))
      return
      ;;
  esac
  local help
  if [[ -z "$command" ]]; then
    help="$("${COMP_WORDS[0]}" --help 2>/dev/null)"
    if [[ "$cur" != -* ]]; then
      COMPREPLY=($(compgen -W "$(sed -n '/^Subcommands:/,/^$/s/^  \([a-z][a-z]*\) .*/\1/p' <<<"$help") help" -- "$cur"))
      return
    fi
  else
    help="$("${COMP_WORDS[0]}" "$command" --help 2>/dev/null)"
  fi
  COMPREPLY=($(compgen -W "$(grep -oE -- '(^|[ ,])--?[A-Za-z][-A-Za-z]*' <<<"$help" | tr -d ' ,' | sort -u)" -- "$cur"))
}
complete -o default -F _tmbs tmbs
