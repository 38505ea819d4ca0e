#!/usr/bin/env bash
# The installation, as a packager or a user with a prefix gets it:
# `cmake --install BUILD --prefix P`, then the installed binary renders an
# installed example scene, `man -l` renders the man page, and the bash
# completion completes commands and options. Usage: install_test.sh BUILD_DIR
set -euo pipefail
build=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
fail() { echo "FAIL: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$prefix" >"$work/install.log" || { cat "$work/install.log"; fail "cmake --install"; }
for f in bin/pathcast share/man/man1/pathcast.1 share/bash-completion/completions/pathcast \
  share/pathcast/scenes/primitives.yaml share/pathcast/paths/orbit.yaml share/pathcast/jobs/example.yaml \
  share/doc/pathcast/README.md lib/pathcast/pathcast_oiio.so; do
  [ -s "$prefix/$f" ] || fail "$f was not installed"
done

exe=$prefix/bin/pathcast
version=$("$exe" --version)
[[ $version =~ ^[0-9]+\.[0-9]+\.[0-9]+ ]] || fail "--version printed '$version'"
"$exe" --help | head -1 | grep -qF "$version" || fail "the help's first line does not name version $version"
status=0
"$exe" >/dev/null 2>"$work/bare.txt" || status=$?
[ "$status" -eq 64 ] || fail "a bare pathcast exited $status, not 64"
grep -q "^Subcommands:" "$work/bare.txt" || fail "a bare pathcast did not print the short help"

# The installed binary on the installed examples (two small frames).
"$exe" render "$prefix/share/pathcast/scenes/primitives.yaml" "$prefix/share/pathcast/paths/orbit.yaml" \
  -o "$work/out/frame_####.png" --width 64 --height 36 --frames 0-1 --quiet
[ -s "$work/out/frame_0000.png" ] && [ -s "$work/out/frame_0001.png" ] || fail "the installed binary wrote no frames"

# A textured scene: its texture is decoded, and sampled, by the image module,
# found from the installed binary as ../lib/pathcast/ (not from the build
# tree, so no PATHCAST_IMAGE_MODULE).
env -u PATHCAST_IMAGE_MODULE "$exe" render "$prefix/share/pathcast/scenes/textured.yaml" \
  "$prefix/share/pathcast/paths/orbit.yaml" -o "$work/tex/frame_####.png" --width 64 --height 36 --frames 0 --quiet \
  || fail "the installed binary could not render the textured scene"
[ -s "$work/tex/frame_0000.png" ] || fail "the installed binary wrote no textured frame"
# ...and the video of the frames (all of the path's, tiny), read back through the module too.
env -u PATHCAST_IMAGE_MODULE "$exe" render "$prefix/share/pathcast/scenes/primitives.yaml" \
  "$prefix/share/pathcast/paths/orbit.yaml" -o "$work/vid/frame_####.png" --width 32 --height 18 --spp 1 \
  --video "$work/vid/orbit.mp4" --quiet || fail "the installed binary could not encode a video"
[ -s "$work/vid/orbit.mp4" ] || fail "the installed binary wrote no video"
# Without its module the binary says which file it tried, exit 70, before any frame.
mv "$prefix/lib/pathcast/pathcast_oiio.so" "$work/moved.so"
status=0
env -u PATHCAST_IMAGE_MODULE "$exe" render "$prefix/share/pathcast/scenes/textured.yaml" \
  "$prefix/share/pathcast/paths/orbit.yaml" -o "$work/none/frame_####.png" --width 64 --height 36 --frames 0 \
  --quiet 2>"$work/none.txt" || status=$?
[ "$status" -eq 70 ] || fail "a textured render without the image module exited $status, not 70"
grep -qF "$prefix/lib/pathcast/pathcast_oiio.so" "$work/none.txt" || fail "the error does not name the module: $(cat "$work/none.txt")"
[ "$(wc -l <"$work/none.txt")" -eq 1 ] || fail "the error is not one line: $(cat "$work/none.txt")"
[ ! -e "$work/none" ] || [ -z "$(ls -A "$work/none")" ] || fail "frames were written without the image module"
# An untextured render to PNG needs no module at all.
env -u PATHCAST_IMAGE_MODULE "$exe" render "$prefix/share/pathcast/scenes/primitives.yaml" \
  "$prefix/share/pathcast/paths/orbit.yaml" -o "$work/plain/frame_####.png" --width 64 --height 36 --frames 0 --quiet \
  || fail "an untextured render needed the image module"
mv "$work/moved.so" "$prefix/lib/pathcast/pathcast_oiio.so"

# The man page renders and documents the commands and the exit statuses.
page=$(LC_ALL=C.UTF-8 MANWIDTH=100 man -l -P cat "$prefix/share/man/man1/pathcast.1" 2>/dev/null)
for want in render compare batch "EXIT STATUS" "--frames"; do
  grep -qF -- "$want" <<<"$page" || fail "the man page does not mention '$want'"
done

# The completion, under bash: `pathcast ren` -> render, `pathcast render --fra` -> --frames.
complete_words() {
  bash --norc --noprofile -c 'source "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); _pathcast; echo "${COMPREPLY[*]}"' \
    _ "$prefix/share/bash-completion/completions/pathcast" "$@"
}
[ "$(complete_words pathcast ren)" = render ] || fail "'pathcast ren' completes to '$(complete_words pathcast ren)'"
[ "$(complete_words pathcast render --fra)" = --frames ] || fail "'pathcast render --fra' completes to '$(complete_words pathcast render --fra)'"
[ -z "$(complete_words pathcast render --no-such-opt)" ] || fail "an unknown option completed"
echo "install test: ok ($prefix)"
