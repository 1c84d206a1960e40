#!/usr/bin/env bash
# Outputs on a device that fills up (a small tmpfs): vdem stops with one line naming the file it
# could not write (exit 2), and no file under its final name is truncated: every .vtp is whole,
# the .pvd lists only whole frames, a checkpoint is a whole HDF5 file, a trajectory is either
# whole under its name or left as NAME.part. Several sizes, so that each writer meets the full
# device in some run. Needs root to mount; skipped (77) otherwise.
set -uo pipefail
vdem=$1 scene=$2 work=$3
if [ "$(id -u)" -ne 0 ]; then echo "skipped: mounting a small tmpfs needs root"; exit 77; fi
rm -rf "$work" && mkdir -p "$work/mnt"
mnt=$work/mnt
for size in 12k 20k 32k 136k; do # the .pvd, the CSV, a frame, a checkpoint meet it first
  if ! mount -t tmpfs -o "size=$size" tmpfs "$mnt" 2> "$work/mount.err"; then
    echo "skipped: cannot mount a tmpfs: $(cat "$work/mount.err")"; exit 77
  fi
  "$vdem" run "$scene" --quiet --output-dir "$mnt" > "$work/stdout" 2> "$work/stderr"
  code=$?
  status=0
  if [ "$code" -ne 2 ]; then
    echo "size $size: exit code $code, expected 2"; cat "$work/stderr"; status=1
  elif [ "$(wc -l < "$work/stderr")" -ne 1 ] ||
       ! grep -Eq "^error: $mnt/[^:]+: cannot be written: No space left on device$" "$work/stderr"; then
    echo "size $size: not one line naming the file and the full device:"; cat "$work/stderr"; status=1
  else
    echo "size $size: $(tail -n 1 "$work/stderr")"
  fi
  /usr/bin/python3 - "$mnt" <<'PY' || status=1
import os, struct, sys, xml.etree.ElementTree as ET
d = sys.argv[1]
names = sorted(os.listdir(d))
for n in names:
    f = os.path.join(d, n)
    data = open(f, "rb").read()
    if n.endswith(".part"):
        continue  # a temporary: its name says it is not whole
    if n.endswith(".vtp"):
        assert b"</VTKFile>" in data[-64:], f"{n} is truncated"
    elif n.endswith(".pvd"):
        for ds in ET.fromstring(data).find("Collection").findall("DataSet"):
            frame = os.path.join(d, ds.get("file"))
            assert b"</VTKFile>" in open(frame, "rb").read()[-64:], f"{frame} listed, not whole"
    elif n.endswith(".h5"):
        assert data[:8] == b"\x89HDF\r\n\x1a\n", f"{n} is not HDF5"
        version = data[8]
        at = {0: 40, 1: 44, 2: 28, 3: 28}[version]
        (eof,) = struct.unpack("<Q", data[at:at + 8])
        assert eof == len(data), f"{n}: {len(data)} bytes, its superblock says {eof}"
    elif n.endswith(".csv"):
        lines = data.decode().splitlines()
        assert data.endswith(b"\n") and all(len(l.split(",")) == 9 for l in lines), f"{n} cut"
print(f"  files checked: {' '.join(names)}")
PY
  umount "$mnt"
  [ "$status" -eq 0 ] || exit 1
done
