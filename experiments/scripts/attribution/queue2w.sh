#!/usr/bin/env bash
# After the attribution queue (pid $1) ends, run window jobs $2 (queue_w.sh).
while kill -0 "$1" 2>/dev/null; do sleep 15; done
echo "pid $1 ended $(date -u +%FT%TZ)" >> /work/attr/walltimes.txt
exec /work/attr/queue_w.sh "$2"
