# Sourced by the bench scripts: readings of a GNU time -v report, and the median of numbers.
#   wallSeconds FILE, cpuSeconds FILE (user + system), peakMiB FILE (MB = 2^20 bytes)
wallSeconds() { awk -F': ' '/Elapsed \(wall clock\)/ {n = split($2, t, ":"); s = 0; for (i = 1; i <= n; ++i) s = s * 60 + t[i]; print s}' "$1"; }
cpuSeconds() { awk -F': ' '/User time/ {u = $2} /System time/ {s = $2} END {print u + s}' "$1"; }
peakMiB() { awk -F': ' '/Maximum resident set size/ {print $2 / 1024}' "$1"; }
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}'; }
