"""An initramfs (the kernel's "newc" cpio format, uncompressed) made of this machine's own files:
programs with the shared libraries ldd finds for them, each at its own path, the symbolic links
along those paths kept (/lib -> usr/lib on a merged-/usr Debian), so that the guest resolves
them as this machine does. Programs go in without their debug information. Standard library
only, no cpio tool needed."""

import os
import stat
import subprocess
import tempfile


class Initramfs:
    def __init__(self):
        self._entries = {}  # archive path -> (mode, data), in the order they were added
        self._scratch = tempfile.TemporaryDirectory(prefix="aras-initramfs-")

    def add_program(self, program, as_path=None):
        """An ELF program and every library it loads (its interpreter among them)."""
        self._add_stripped(program, as_path or program)
        for library in _libraries(program):
            self._add_host_path(library, stripped=True)

    def add_tree(self, directory):
        for parent, _, files in os.walk(directory):
            self._add_host_path(parent)
            for name in files:
                self._add_host_path(os.path.join(parent, name))

    def add_file(self, host_path, as_path, mode=0o644):
        with open(host_path, "rb") as f:
            self.add_bytes(as_path, f.read(), mode)

    def add_bytes(self, as_path, data, mode=0o644):
        self._add_parents(as_path)
        self._entries[as_path] = (stat.S_IFREG | mode, data)

    def add_symlink(self, as_path, target):
        self._add_parents(as_path)
        self._entries[as_path] = (stat.S_IFLNK | 0o777, target.encode())

    def size(self):
        return sum(len(data) for _, data in self._entries.values())

    def write(self, path):
        with open(path, "wb") as out:
            for number, (name, (mode, data)) in enumerate(self._entries.items(), start=1):
                _write_entry(out, number, name.lstrip("/"), mode, data)
            _write_entry(out, 0, "TRAILER!!!", 0, b"")

    # Archive paths that are not the host's own: plain directories above them.
    def _add_parents(self, as_path):
        parent = os.path.dirname(as_path)
        if parent != "/" and parent not in self._entries:
            self._add_parents(parent)
            self._entries[parent] = (stat.S_IFDIR | 0o755, b"")

    # A host path as the host resolves it: its directories, and every symbolic link on the way.
    def _add_host_path(self, path, stripped=False):
        path = os.path.abspath(path)
        parent = os.path.dirname(path)
        if parent != "/":
            self._add_host_path(parent)
        name = os.path.join(os.path.realpath(parent), os.path.basename(path))
        if name in self._entries:
            return
        if os.path.islink(name):
            target = os.readlink(name)
            self._entries[name] = (stat.S_IFLNK | 0o777, target.encode())
            self._add_host_path(os.path.join(os.path.dirname(name), target), stripped)
        elif os.path.isdir(name):
            self._entries[name] = (stat.S_IFDIR | 0o755, b"")
        elif stripped:
            self._add_stripped(name, name)
        else:
            self.add_file(name, name, stat.S_IMODE(os.stat(name).st_mode))

    def _add_stripped(self, host_path, as_path):
        copy = os.path.join(self._scratch.name, "stripped")
        subprocess.run(["objcopy", "--strip-debug", host_path, copy], check=True)
        if as_path == host_path:
            self._add_host_path(os.path.dirname(host_path))
            as_path = os.path.join(os.path.realpath(os.path.dirname(host_path)),
                                   os.path.basename(host_path))
        self.add_file(copy, as_path, 0o755)


def _libraries(program):
    """What ldd says the program loads; nothing for a static one."""
    result = subprocess.run(["ldd", program], capture_output=True, text=True)
    libraries = []
    for line in result.stdout.splitlines():
        words = line.split()
        if "=>" in words and len(words) > words.index("=>") + 1:
            candidate = words[words.index("=>") + 1]
        elif words and words[0].startswith("/"):
            candidate = words[0]
        else:
            continue
        if candidate.startswith("/"):
            libraries.append(candidate)
    return libraries


def _write_entry(out, inode, name, mode, data):
    encoded = name.encode() + b"\0"
    fields = [inode, mode, 0, 0, 2 if stat.S_ISDIR(mode) else 1, 0, len(data), 0, 0, 0, 0,
              len(encoded), 0]
    header = b"070701" + b"".join(b"%08X" % field for field in fields)
    out.write(header + encoded + b"\0" * (-(len(header) + len(encoded)) % 4))
    out.write(data + b"\0" * (-len(data) % 4))
