#!/usr/bin/env bash
# install_and_rebuild.sh SOURCE_DIR BUILD_DIR CMAKE_GENERATOR CXX [PYTHON]
#
# tripodyn used the way another project uses it, with the README's snippets
# run exactly as written (tests/package/readme_snippet.sh extracts them):
#  1. "install": cmake --install into a temporary prefix ($HOME is a
#     temporary folder, `build` a link to BUILD_DIR);
#  2. "downstream-cmake" is the CMakeLists.txt of a new project holding
#     examples/arm2's arm2.yaml and main.cpp; "downstream-build" configures,
#     builds and runs it against the installed package (find_package);
#  3. "regenerate" changes a parameter of arm2.yaml and rebuilds: the log
#     must show arm2 regenerated and recompiled and the other model (leg3)
#     not, and the program's output must change;
#  4. examples/ configures as a project of its own against the package;
#     arm2 and the swing-leg controller build and run;
#  5. "ci-diff", "controller" and "urdf" run in a folder that looks like the
#     repository;
#  6. with PYTHON (the interpreter the bindings are built for, first on PATH
#     as `python3`): "python-tour" on the build tree, then
#     "python-downstream-cmake" and "python-downstream-run": arm2 as a Python
#     module against the installed package prints my_controller's tau.
# Between 2 and 3, "downstream-view" writes arm2's viewer page (checked in
# headless Chromium where it is installed); the Python module's view() must
# write the same poses.
set -euo pipefail
src=$1 build_dir=$2 generator=$3 cxx=$4 python=${5:-}
snippet() { "$src/tests/package/readme_snippet.sh" "$src/README.md" "$1"; }
work=$(mktemp -d "${TMPDIR:-/tmp}/tripodyn-package-XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
export HOME=$work CMAKE_GENERATOR=$generator CXX=$cxx
prefix=$HOME/opt/tripodyn

# 1. install
mkdir "$work/repo" && cd "$work/repo"
ln -s "$build_dir" build
for d in generated models README.md; do ln -s "$src/$d" "$d"; done
snippet install > install.sh
bash -e install.sh > "$work/install.log"
for f in bin/tripodyn-gen bin/tripodyn lib/cmake/tripodyn/tripodynConfig.cmake \
         lib/cmake/tripodyn/tripodynConfigVersion.cmake include/tripodyn/forward_dynamics.hpp share/tripodyn/models/leg3.yaml; do
  [ -e "$prefix/$f" ] || fail "not installed: $f"
done

# 2. a new project against the package
mkdir "$work/my_robot" && cd "$work/my_robot"
cp "$src/examples/arm2/arm2.yaml" "$src/examples/arm2/main.cpp" .
snippet downstream-cmake > CMakeLists.txt
snippet downstream-build > build.sh
bash -e build.sh > "$work/build1.log" 2>&1 || { cat "$work/build1.log"; fail "downstream build"; }
grep -q "tripodyn-gen: deriving arm2" "$work/build1.log" || fail "first build did not generate arm2"
grep -q "tripodyn-gen: deriving leg3" "$work/build1.log" || fail "first build did not generate leg3"
before=$(./build/my_controller)

# the viewer page of arm2, through the installed tripodyn/viewer/model_page.hpp (three.js of Debian's libjs-three)
if [ -e /usr/share/javascript/three/three.min.js ] || [ -n "${TRIPODYN_THREE_JS_DIR:-}" ]; then
  snippet downstream-view > view.sh
  bash -e view.sh > "$work/view.log" || { cat "$work/view.log"; fail "downstream-view snippet"; }
  grep -q '^window.TRIPODYN_MOTION = {"model":"arm2","frames":\["L1","L2"\],"parents":\[-1,0\],"contacts":\["tip"\]' arm2.html ||
    fail "arm2.html holds no motion of arm2's frames"
  rows=$(grep -o '"t":\[[^]]*\]' arm2.html | tr -cd ',' | wc -c)
  [ "$rows" -eq 200 ] || fail "arm2.html: $((rows + 1)) times, expected 201 (2 s every 0.01 s)"
  if command -v chromium > /dev/null; then  # the page in a real browser: no console error, a drawn canvas
    chromium --headless=new --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader --enable-logging=stderr \
      --v=0 --user-data-dir="$work/chromium" --window-size=800,600 --virtual-time-budget=4000 --dump-dom \
      "file://$PWD/arm2.html#selftest" > "$work/arm2-dom.html" 2> "$work/chromium.log" || fail "chromium on arm2.html"
    ! grep -q CONSOLE "$work/chromium.log" || { cat "$work/chromium.log"; fail "arm2.html: a console message"; }
    grep -q '"ok":true,"rows":201' "$work/arm2-dom.html" || fail "arm2.html: no self-test result in the browser"
    grep -Eq '"distinct_colours":([3-9]|[1-9][0-9]+)[,}]' "$work/arm2-dom.html" || fail "arm2.html: a blank canvas"
  fi
fi

# a build with nothing changed does nothing
cmake --build build > "$work/build2.log" 2>&1
if grep -q "tripodyn-gen: deriving" "$work/build2.log"; then cat "$work/build2.log"; fail "a no-op build regenerated"; fi

# 3. change a parameter, rebuild
cp arm2.yaml arm2.yaml.before
snippet regenerate > regenerate.sh
bash -e regenerate.sh > "$work/build3.log" 2>&1 || { cat "$work/build3.log"; fail "rebuild"; }
cat "$work/build3.log"
! cmp -s arm2.yaml arm2.yaml.before || fail "the regenerate snippet did not change arm2.yaml"
grep -q "tripodyn-gen: deriving arm2 " "$work/build3.log" || fail "arm2 was not regenerated"
others=$(grep "tripodyn-gen: deriving" "$work/build3.log" | grep -v "deriving arm2 " || true)
[ -z "$others" ] || fail "other models regenerated: $others"
recompiled=$(grep -o "generated/[A-Za-z0-9_]*\.cpp\.o" "$work/build3.log" | sort -u | tr '\n' ' ')
[ "$recompiled" = "generated/arm2.cpp.o " ] || fail "recompiled generated code: $recompiled"
after=$(./build/my_controller)
echo "before: $before"
echo "after:  $after"
[ "$before" != "$after" ] || fail "my_controller prints the same after the change"

# 4. examples/ as a project of its own
cp -r "$src/examples" "$work/examples"
cmake -S "$work/examples" -B "$work/examples-build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" \
  > "$work/examples-configure.log" || { cat "$work/examples-configure.log"; fail "configure examples/"; }
# (tripod15's gravity compensation is built and tested in tripodyn's own
# build; here it would add a minute of compiling for CI's 2 cores)
cmake --build "$work/examples-build" --target example_arm2 example_swing_leg > "$work/examples-build.log" 2>&1 ||
  { cat "$work/examples-build.log"; fail "build examples/"; }
for program in example_arm2 example_swing_leg; do
  "$work/examples-build/$program" > /dev/null || fail "$program (examples/ against the package)"
done

# 5. the repository snippets, with the installed programs on PATH
cd "$work/repo"
snippet ci-diff > ci-diff.sh
bash -e ci-diff.sh || fail "ci-diff snippet"
snippet controller > controller.sh
bash -e controller.sh > "$work/controller.log" || fail "controller snippet"
grep -q "max foot error" "$work/controller.log" || fail "the swing-leg example prints no tracking error"
snippet urdf > urdf.sh
PATH="$prefix/bin:$PATH" bash -e urdf.sh || fail "urdf snippet"
[ -s prototype.yaml ] && [ -s generated-prototype/prototype.hpp ] && [ -s leg3.urdf ] || fail "urdf snippet outputs"

# 6. Python: the build tree's package, then a model of one's own against the installed one
if [ -n "$python" ]; then
  ls "$prefix"/lib/python3*/*-packages/tripodyn/tripodyn_model_leg3*.so > /dev/null || fail "not installed: the Python package"
  pybin=$(mktemp -d "$work/pybin-XXXXXX")
  ln -s "$python" "$pybin/python3"
  export PATH="$pybin:$PATH"
  snippet python-tour > python-tour.sh
  bash -e python-tour.sh > "$work/python-tour.log" || { cat "$work/python-tour.log"; fail "python-tour snippet"; }
  grep -q "(10000, 15)" "$work/python-tour.log" || fail "python-tour printed no batch shape"
  mkdir "$work/my_robot_py" && cd "$work/my_robot_py"
  cp "$src/examples/arm2/arm2.yaml" .
  snippet python-downstream-cmake > CMakeLists.txt
  snippet python-downstream-run > run.sh
  bash -e run.sh > "$work/python-run.log" 2>&1 || { cat "$work/python-run.log"; fail "python-downstream-run"; }
  from_python=$(grep "^tau to hold" "$work/python-run.log")
  from_cpp=$(echo "$before" | grep "^tau to hold")
  echo "python: $from_python"
  [ "$from_python" = "$from_cpp" ] || fail "the Python module of arm2 gives '$from_python', my_controller '$from_cpp'"
  # the same run's page from Python and from C++: the same poses, to the last digit
  if [ -s "$work/my_robot/arm2.html" ]; then
    grep "^window.TRIPODYN_MOTION" arm2_py.html > "$work/motion_py.json" || fail "arm2_py.html holds no motion"
    grep "^window.TRIPODYN_MOTION" "$work/my_robot/arm2.html" > "$work/motion_cpp.json"
    cmp -s "$work/motion_py.json" "$work/motion_cpp.json" || fail "arm2_py.html and my_controller's arm2.html differ"
  fi
fi
echo "package test passed"
