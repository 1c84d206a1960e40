# Sourced by the pvbatch tests: render_with_retries LOG calls the caller's render() up to four
# times. Xvfb can lose a race for its display, and on a loaded machine pvbatch sometimes cannot
# connect to a fresh one ("bad X server connection"); each failed try's first error is printed,
# and the last one's whole log.
render_with_retries() {
  local log=$1 try
  for try in 1 2 3 4; do
    render > "$log" 2>&1 && return 0
    grep -m1 "ERR|" "$log" || tail -3 "$log"
    [ "$try" = 4 ] && { cat "$log"; return 1; }
    echo "retrying ($try of 4 failed)"
  done
}
