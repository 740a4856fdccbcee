"""Every system file the build compiles against or links is installed by deploy/aras: it belongs
to a package of its list or to a dependency of one. A bare Debian 12 machine has nothing else, so
a file from any other package (liblapack.so, found here only because the development machine
happened to have liblapack-dev) would break the README's commands there.

usage: packages_test.py DEPLOY_SCRIPT BUILD_DIR
"""

import glob
import os
import re
import shlex
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import check  # noqa: E402


def listed_packages(deploy_script):
    text = open(deploy_script).read()
    match = re.search(r"^packages=\((.*?)^\)", text, re.S | re.M)
    check(match is not None, "%s: no packages=( ... ) list" % deploy_script)
    words = [w for line in match.group(1).splitlines() for w in line.split("#")[0].split()]
    return set(words)


def file_owners():
    """path -> package, from dpkg's file lists (dpkg -S for thousands of files is slow)."""
    owners = {}
    for listing in glob.glob("/var/lib/dpkg/info/*.list"):
        package = os.path.basename(listing)[:-len(".list")].split(":")[0]
        for line in open(listing, errors="replace"):
            owners.setdefault(line.rstrip("\n"), package)
    return owners


def installed_dependencies(packages):
    """The packages and, recursively, every installed package they depend on."""
    closure, todo = set(), list(packages)
    while todo:
        package = todo.pop()
        if package in closure:
            continue
        closure.add(package)
        result = subprocess.run(["dpkg-query", "-W", "-f=${Depends}, ${Pre-Depends}", package],
                                capture_output=True, text=True)
        for alternative in re.split(r"[,|]", result.stdout):
            name = alternative.strip().split(" ")[0].split(":")[0]
            if name:
                todo.append(name)
    return closure


def library_file(name, where):
    """The file `-lNAME` links, as the compiler driver finds it (shared first, then static)."""
    for suffix in (".so", ".a"):
        found = subprocess.run(["c++", "-print-file-name=lib%s%s" % (name, suffix)],
                               capture_output=True, text=True).stdout.strip()
        if os.path.isabs(found):
            return found
    check(False, "%s: the linker cannot find lib%s" % (where, name))


def consumed_files(build_dir):
    """System headers (compiler depfiles) and libraries (link lines) the build used."""
    files = set()
    for depfile in glob.glob(os.path.join(build_dir, "**", "*.o.d"), recursive=True):
        for token in open(depfile).read().replace("\\\n", " ").split():
            if token.startswith("/usr/") and not token.endswith(":"):
                files.add(token)
    for link in glob.glob(os.path.join(build_dir, "**", "link.txt"), recursive=True):
        for token in shlex.split(open(link).read()):
            if token.startswith("/usr/") and (".so" in token or token.endswith(".a")):
                files.add(token)
            elif token.startswith("-l"):
                files.add(library_file(token[2:], link))
    return files


def owner_of(path, owners):
    """The package that installs `path`. A link is the package of the first link in its chain
    that dpkg knows: /usr/lib/.../liblapack.so is a link into /etc/alternatives made by
    update-alternatives and belongs to liblapack-dev, not to liblapack3 where the chain ends."""
    path, seen = os.path.normpath(path), set()
    while path not in seen:
        seen.add(path)
        # usrmerge: dpkg may list a file under /lib while the compiler saw /usr/lib.
        for variant in (path, re.sub(r"^/usr/", "/", path)):
            if variant in owners:
                return owners[variant]
        if not os.path.islink(path):
            break
        path = os.path.normpath(os.path.join(os.path.dirname(path), os.readlink(path)))
    return None


def main(deploy_script, build_dir):
    listed = listed_packages(deploy_script)
    allowed = installed_dependencies(listed)
    owners = file_owners()
    files = consumed_files(build_dir)
    check(len(files) > 100, "only %d system files found in %s: not a build tree?" % (len(files), build_dir))
    unlisted = {}
    for path in sorted(files):
        package = owner_of(path, owners)
        if package is None:
            unlisted.setdefault("(no Debian package)", []).append(path)
        elif package not in allowed:
            unlisted.setdefault(package, []).append(path)
    for package, paths in sorted(unlisted.items()):
        print("%s: %d file(s), e.g. %s" % (package, len(paths), paths[0]))
    check(not unlisted, "the build uses files of packages deploy/aras does not install: %s"
          % ", ".join(sorted(unlisted)))
    print("%d system files of the build, all from %d listed packages and their dependencies"
          % (len(files), len(listed)))


if __name__ == "__main__":
    main(*sys.argv[1:3])
