#!/usr/bin/env python3
"""The package manifests parse and name only what exists.

Usage: manifest_test.py <repo>

PlatformIO (library.json), Zephyr (zephyr/module.yml, zephyr/Kconfig),
ESP-IDF (packaging/esp-idf/adrc/idf_component.yml) and vcpkg
(packaging/vcpkg/ports/adrc/vcpkg.json): each file parses (JSON, YAML), has
the fields its tool requires, and every path it names exists; the include
directory is include/ with the public headers, the one source is
src/adrc_c.cpp. The json and yaml code blocks of docs/packaging.md parse.
(The CMake files of the Zephyr module, the ESP-IDF component and the vcpkg
port run under CMake in the tests next to this one; the versions are
version_test.py's.) Prints one line per check and exits 1 if any fails.
"""
import json
import pathlib
import re
import sys

import yaml

repo = pathlib.Path(sys.argv[1])
failures = 0


def check(ok, what):
    global failures
    print(("ok   " if ok else "FAIL ") + what)
    failures += 0 if ok else 1
    return ok


def load(path, kind):
    try:
        text = (repo / path).read_text()
        return json.loads(text) if kind == "json" else yaml.safe_load(text)
    except (OSError, ValueError, yaml.YAMLError) as e:
        check(False, f"{path} parses as {kind}: {e}")
        return None


# ---- PlatformIO -----------------------------------------------------------------
pio = load("library.json", "json")
if pio is not None:
    check(pio.get("name") == "adrc", "library.json: name adrc")
    for key in ("version", "description", "license", "frameworks", "platforms"):
        check(bool(pio.get(key)), f"library.json: has {key}")
    build = pio.get("build", {})
    check(build.get("includeDir") == "include", "library.json: build.includeDir is include")
    check(build.get("srcDir") == "src", "library.json: build.srcDir is src")
    filters = build.get("srcFilter", [])
    filters = filters if isinstance(filters, list) else filters.split()
    check(filters == ["+<adrc_c.cpp>"], f"library.json: build.srcFilter builds only adrc_c.cpp ({filters})")
    for f in filters:
        check((repo / "src" / f[2:-1]).is_file(), f"library.json: source {f} exists in src/")
    check(any(flag.startswith("-std=") and "++17" in flag for flag in build.get("flags", [])),
          "library.json: build.flags ask for C++17")
    for h in pio.get("headers", []):
        check((repo / "include" / h).is_file(), f"library.json: header {h} exists in include/")
    check(pio.get("headers") and all(h.startswith("adrc/") for h in pio["headers"]),
          "library.json: headers are adrc/...")
    for p in pio.get("export", {}).get("include", []):
        check((repo / p).exists(), f"library.json: export.include {p} exists")
    check(pio.get("license") == "MIT" and (repo / "LICENSE").read_text().startswith("MIT License"),
          "library.json: license MIT, as LICENSE")

# ---- Zephyr -----------------------------------------------------------------------
module = load("zephyr/module.yml", "yaml")
if module is not None:
    check(module.get("name") == "adrc", "zephyr/module.yml: name adrc")
    build = module.get("build", {})
    cmake_dir = build.get("cmake")
    check(cmake_dir is not None and (repo / cmake_dir / "CMakeLists.txt").is_file(),
          f"zephyr/module.yml: build.cmake {cmake_dir!r} has a CMakeLists.txt")
    kconfig = build.get("kconfig")
    check(kconfig is not None and (repo / kconfig).is_file(), f"zephyr/module.yml: build.kconfig {kconfig!r} exists")
    if kconfig and (repo / kconfig).is_file():
        text = (repo / kconfig).read_text()
        check(re.search(r"^config ADRC$", text, re.M) is not None, f"{kconfig}: defines config ADRC")
        check(re.search(r"^\tbool \"", text, re.M) is not None, f"{kconfig}: ADRC is a bool with a prompt")
        check(re.search(r"^\tdepends on CPP$", text, re.M) is not None, f"{kconfig}: ADRC depends on CPP (C++)")
        cmake_text = (repo / cmake_dir / "CMakeLists.txt").read_text()
        symbols = set(re.findall(r"CONFIG_([A-Z0-9_]+)", cmake_text))
        defined = set(re.findall(r"^config ([A-Z0-9_]+)$", text, re.M))
        check(symbols <= defined, f"zephyr/CMakeLists.txt uses only symbols the Kconfig defines ({sorted(symbols)})")

# ---- ESP-IDF ----------------------------------------------------------------------
idf = load("packaging/esp-idf/adrc/idf_component.yml", "yaml")
if idf is not None:
    for key in ("version", "description", "license"):
        check(bool(idf.get(key)), f"idf_component.yml: has {key}")
    check(isinstance(idf.get("version"), str), "idf_component.yml: version is a string (quoted)")
    deps = idf.get("dependencies", {})
    check("idf" in deps, f"idf_component.yml: states the ESP-IDF version it needs ({deps.get('idf')})")
    check((repo / "packaging/esp-idf/adrc/CMakeLists.txt").is_file(), "packaging/esp-idf/adrc/CMakeLists.txt exists")

# ---- vcpkg ------------------------------------------------------------------------
port = load("packaging/vcpkg/ports/adrc/vcpkg.json", "json")
if port is not None:
    check(port.get("name") == "adrc", "vcpkg.json: name adrc")
    check(re.fullmatch(r"\d+\.\d+\.\d+", str(port.get("version", ""))) is not None,
          "vcpkg.json: version is x.y.z (\"version\", the relaxed scheme)")
    for key in ("description", "license"):
        check(bool(port.get(key)), f"vcpkg.json: has {key}")
    dep_names = {d["name"] if isinstance(d, dict) else d for d in port.get("dependencies", [])}
    portfile = (repo / "packaging/vcpkg/ports/adrc/portfile.cmake").read_text()
    for helper, dep in (("vcpkg_cmake_configure", "vcpkg-cmake"), ("vcpkg_cmake_config_fixup", "vcpkg-cmake-config")):
        if helper in portfile:
            check(dep in dep_names and all(d.get("host") for d in port["dependencies"]
                                           if isinstance(d, dict) and d["name"] == dep),
                  f"vcpkg.json: the portfile's {helper} comes from the host dependency {dep}")

# ---- What every package builds from -------------------------------------------------
check((repo / "include/adrc/adrc.hpp").is_file() and (repo / "include/adrc/adrc.h").is_file(),
      "include/adrc/ holds the C++ and C entry headers")
check((repo / "src/adrc_c.cpp").is_file() and sorted(p.name for p in (repo / "src").iterdir()) == ["adrc_c.cpp"],
      "src/ holds the C API's one source, adrc_c.cpp")

# ---- docs/packaging.md: its json and yaml blocks parse --------------------------------
doc = repo / "docs" / "packaging.md"
if check(doc.is_file(), "docs/packaging.md exists"):
    blocks = re.findall(r"^```(json|yaml)\n(.*?)^```$", doc.read_text(), re.M | re.S)
    check(len(blocks) >= 2, f"docs/packaging.md has json and yaml blocks ({len(blocks)})")
    for n, (kind, body) in enumerate(blocks, 1):
        try:
            json.loads(body) if kind == "json" else yaml.safe_load(body)
            check(True, f"docs/packaging.md block {n} parses as {kind}")
        except (ValueError, yaml.YAMLError) as e:
            check(False, f"docs/packaging.md block {n} parses as {kind}: {e}")

print(f"manifests: {failures} failed")
sys.exit(1 if failures else 0)
