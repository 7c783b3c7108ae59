"""Start a command confined: limits on memory and file size, and (on Linux) Landlock.

Run as a script in front of the command it confines, with the standard library only::

    python -I -S _confine.py --memory BYTES --read DIR ... --write DIR -- CMD ...

It sets the limits on itself, restricts itself with Landlock (Linux 5.13 and later: the
process and everything it starts can read only under the ``--read`` folders and write
only under the ``--write`` ones, cannot signal or trace a process outside, and with
``--no-network`` cannot open TCP connections), then replaces itself with CMD. Nothing
here needs privileges: Landlock is the kernel's sandbox for unprivileged processes.

Imported as ``polar2d.handin._confine``, it tells the grader whether Landlock is there
(:func:`landlock_abi`).
"""

import argparse
import ctypes
import os
import struct
import sys

# the syscall numbers of Landlock (the same on every architecture Linux has)
_CREATE_RULESET, _ADD_RULE, _RESTRICT_SELF = 444, 445, 446
_CREATE_RULESET_VERSION = 1 << 0
_RULE_PATH_BENEATH, _RULE_NET_PORT = 1, 2
_PR_SET_NO_NEW_PRIVS = 38

# filesystem rights, by the ABI version that brought them
_EXECUTE, _WRITE_FILE, _READ_FILE, _READ_DIR = 1 << 0, 1 << 1, 1 << 2, 1 << 3
_ALL_FS = {1: (1 << 13) - 1, 2: (1 << 14) - 1, 3: (1 << 15) - 1, 5: (1 << 16) - 1}
_IOCTL_DEV = 1 << 15  # ABI 5
_NET_BIND_TCP, _NET_CONNECT_TCP = 1 << 0, 1 << 1  # ABI 4
_SCOPE_ABSTRACT_UNIX_SOCKET, _SCOPE_SIGNAL = 1 << 0, 1 << 1  # ABI 6

_TRUNCATE = 1 << 14  # ABI 3
_READ = _EXECUTE | _READ_FILE | _READ_DIR
_FILE_RIGHTS = _EXECUTE | _WRITE_FILE | _READ_FILE | _TRUNCATE | _IOCTL_DEV  # all a file takes
_DEVICES = _READ | _WRITE_FILE | _IOCTL_DEV  # /dev/null, /dev/urandom, a terminal


def _libc() -> ctypes.CDLL:
    libc = ctypes.CDLL(None, use_errno=True)
    libc.syscall.restype = ctypes.c_long
    return libc


def landlock_abi() -> int:
    """The Landlock ABI version of this kernel, or 0 where there is none.

    >>> landlock_abi() >= 0
    True
    """
    if not sys.platform.startswith("linux"):
        return 0
    try:
        abi = _libc().syscall(_CREATE_RULESET, None, 0, _CREATE_RULESET_VERSION)
    except (OSError, AttributeError):
        return 0
    return max(int(abi), 0)


def _fs_rights(abi: int) -> int:
    return _ALL_FS[max(v for v in _ALL_FS if v <= abi)]


def landlock(
    read: list[str] | tuple[str, ...],
    write: list[str] | tuple[str, ...],
    devices: list[str] | tuple[str, ...] = (),
    network: bool = True,
) -> int:
    """Restrict this process (and what it starts) to reading `read` and writing `write`.

    `devices` (such as ``/dev``) may be read, written and controlled, but nothing made
    or removed in them.
    Returns the ABI version used, or 0 when the kernel has no Landlock (nothing is
    restricted then). Folders that do not exist are skipped.
    """
    abi = landlock_abi()
    if abi < 1:
        return 0
    libc = _libc()
    handled = _fs_rights(abi)
    net = 0 if network or abi < 4 else _NET_BIND_TCP | _NET_CONNECT_TCP
    scoped = _SCOPE_ABSTRACT_UNIX_SOCKET | _SCOPE_SIGNAL if abi >= 6 else 0
    attr = struct.pack("QQQ", handled, net, scoped)[: 8 if abi < 4 else 16 if abi < 6 else 24]
    ruleset = libc.syscall(_CREATE_RULESET, attr, len(attr), 0)
    if ruleset < 0:
        raise OSError(ctypes.get_errno(), "landlock_create_ruleset failed")
    try:
        rules = [(p, _READ) for p in read] + [(p, handled) for p in write]
        rules += [(p, _DEVICES) for p in devices]
        for path, rights in rules:
            try:
                fd = os.open(path, os.O_PATH | os.O_CLOEXEC)
            except OSError:
                continue
            try:
                if not os.path.isdir(path):  # a file: only the rights a file can have
                    rights &= _FILE_RIGHTS
                rule = struct.pack("=Qi", rights & handled, fd)
                if libc.syscall(_ADD_RULE, ruleset, _RULE_PATH_BENEATH, rule, 0) != 0:
                    raise OSError(ctypes.get_errno(), f"landlock_add_rule failed for {path}")
            finally:
                os.close(fd)
        if libc.prctl(_PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0:
            raise OSError(ctypes.get_errno(), "prctl(PR_SET_NO_NEW_PRIVS) failed")
        if libc.syscall(_RESTRICT_SELF, ruleset, 0) != 0:
            raise OSError(ctypes.get_errno(), "landlock_restrict_self failed")
    finally:
        os.close(ruleset)
    return abi


def limit(memory: int | None = None, file_size: int | None = None) -> None:
    """Cap this process's address space and the size of any file it writes (POSIX)."""
    try:
        import resource
    except ImportError:  # Windows: no limits
        return
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    for kind, value in ((resource.RLIMIT_AS, memory), (resource.RLIMIT_FSIZE, file_size)):
        if value:
            resource.setrlimit(kind, (int(value), int(value)))


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog="_confine.py", description=__doc__.splitlines()[0])
    parser.add_argument("--memory", type=int, help="address space limit, bytes")
    parser.add_argument("--file-size", type=int, help="largest file it may write, bytes")
    parser.add_argument("--read", action="append", default=[], help="a folder it may read")
    parser.add_argument("--write", action="append", default=[], help="a folder it may write")
    parser.add_argument("--devices", action="append", default=[], help="e.g. /dev")
    parser.add_argument("--no-network", action="store_true", help="no TCP bind or connect")
    parser.add_argument("command", nargs=argparse.REMAINDER)
    args = parser.parse_args(argv)
    command = args.command[1:] if args.command[:1] == ["--"] else args.command
    if not command:
        parser.error("no command to run after --")
    limit(args.memory, args.file_size)
    landlock(args.read, args.write, args.devices, network=not args.no_network)
    os.execv(command[0], command)


if __name__ == "__main__":
    main()
