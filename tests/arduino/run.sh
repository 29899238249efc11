#!/bin/sh
# make arduino-test: the Arduino library's metadata (every field the Arduino library
# specification 1.5 requires in library.properties; library.json parses and names what
# PlatformIO needs), and the KneeTorque sketch through tests/arduino/arduino_shim.cpp on the
# host and on the Cortex-M4F under QEMU. Ends with "N passed, M failed".
set -u
b=build/arduino
mkdir -p $b
pass=0
fail=0
res() { if [ "$2" = 0 ]; then pass=$((pass + 1)); echo "arduino $1: ok"; else fail=$((fail + 1)); echo "arduino $1: FAILED"; fi; }
missing=""
for key in name version author maintainer sentence paragraph category url architectures; do
    grep -q "^$key=." library.properties || missing="$missing $key"
done
[ -z "$missing" ] || echo "library.properties lacks:$missing"
res "library.properties fields" "$([ -z "$missing" ]; echo $?)"
python3 -c '
import json, sys
j = json.load(open("library.json"))
need = ["name", "version", "description", "keywords", "frameworks", "platforms", "headers"]
miss = [k for k in need if k not in j]
v = open("library.properties").read().split("version=")[1].split()[0]
h = open("walkmech.h").read().split("#define WM_VERSION_STRING \"")[1].split("\"")[0]
c = open("CMakeLists.txt").read().split("project(walkmech VERSION ")[1].split()[0]
sys.exit(1 if miss or not (j["version"] == v == h == c) else 0)'
res "library.json (fields; one version in it, library.properties, CMakeLists.txt, walkmech.h)" $?
python3 -c '
import json, sys
want = open("headers.txt").read().split()
j = json.load(open("library.json"))
props = open("library.properties").read().split("includes=")[1].split()[0].split(",")
exported = [e for e in j["export"]["include"] if e.endswith(".h")]
sys.exit(0 if j["headers"] == props == exported == want else 1)'
res "library.json and library.properties list the headers of headers.txt" $?
if ${GXX:-g++} -std=c++11 -O2 -Wall -Wextra -Werror -I. tests/arduino/arduino_shim.cpp -o $b/host >$b/host.log 2>&1 &&
    ./$b/host >>$b/host.log 2>&1 && tail -n 1 $b/host.log | grep -q ', 0 failed$'; then res "sketch on the host" 0
else res "sketch on the host" 1; cat $b/host.log; fi
if command -v arm-none-eabi-g++ >/dev/null 2>&1 && command -v qemu-system-arm >/dev/null 2>&1; then
    M4F="-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16"
    if arm-none-eabi-gcc -std=c99 -O2 $M4F -c tests/m4f/startup.c -o $b/startup.o >$b/m4f.log 2>&1 &&
        arm-none-eabi-g++ -std=c++11 -O2 -Wall -Wextra -Werror -Wdouble-promotion -fno-exceptions -fno-rtti $M4F \
            -I. -c tests/arduino/arduino_shim.cpp -o $b/shim.o >>$b/m4f.log 2>&1 &&
        arm-none-eabi-gcc $M4F --specs=rdimon.specs -nostartfiles -T tests/m4f/mps2_an386.ld $b/startup.o $b/shim.o \
            -lm -o $b/m4f.elf >>$b/m4f.log 2>&1 &&
        timeout 120 qemu-system-arm -M mps2-an386 -nographic -semihosting-config enable=on,target=native \
            -kernel $b/m4f.elf >>$b/m4f.log 2>&1 && tail -n 1 $b/m4f.log | grep -q ', 0 failed$'; then
        res "sketch on the Cortex-M4F (QEMU)" 0
    else res "sketch on the Cortex-M4F (QEMU)" 1; cat $b/m4f.log; fi
else
    echo "SKIP arduino m4f: arm-none-eabi-g++ or qemu-system-arm not found"
fi
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
