#!/usr/bin/env bash
# Continue a queue after the run already in flight (pid $1) ends: queue.sh's body for the jobs in $2.
# (queue.sh's first lists were re-ordered mid-session: LLM seed 2 moved ahead of the random proposer.)
while kill -0 "$1" 2>/dev/null; do sleep 15; done
echo "pid $1 ended $(date -u +%FT%TZ)" >> /work/attr/walltimes.txt
exec /work/attr/queue.sh "$2"
