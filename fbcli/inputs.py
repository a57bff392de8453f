"""Files read from outside (a config, an import): regular files only, never more than a stated size.

A device (/dev/zero), a FIFO (which would block until someone writes) or a directory is refused
before anything is read, and so is a file larger than the limit, so no input can fill memory or
hang fbcli.
"""
from __future__ import annotations

import errno
import os
import stat


class Refused(ValueError):
    """The file is not one fbcli reads; `en` / `es` say why (without the path)."""

    def __init__(self, en: str, es: str):
        super().__init__(en)
        self.en, self.es = en, es


#: what the usual reasons a file cannot be read or written are called in Spanish (the OS says them in English)
OS_REASONS_ES = {errno.ENOENT: "no existe", errno.EACCES: "no hay permiso", errno.EPERM: "no está permitido",
                 errno.EISDIR: "es un directorio", errno.ENOTDIR: "una parte de la ruta no es un directorio",
                 errno.ELOOP: "demasiados enlaces simbólicos", errno.ENAMETOOLONG: "el nombre es demasiado largo",
                 errno.EROFS: "el sistema de archivos es de solo lectura", errno.ENOSPC: "no queda espacio en el disco",
                 errno.EDQUOT: "se ha superado la cuota de disco", errno.EBUSY: "está ocupado"}


def os_reason(exc: OSError) -> tuple[str, str]:
    """Why `exc` could not read or write a file, in English and Spanish (the OS's words, marked as
    English, when the reason is not a usual one)."""
    en = exc.strerror or str(exc)
    return en, OS_REASONS_ES.get(exc.errno, f"{en} (en inglés)")


def _size(n: int) -> str:
    return f"{n // 2**20} MiB" if n >= 2**20 else f"{n // 1024} KiB"


def read_limited(path: str | os.PathLike, limit: int) -> str:
    """The UTF-8 text of the regular file `path` of at most `limit` bytes.

    Refused (Refused) if it is anything else or larger; OSError, UnicodeDecodeError as open/decode
    raise them. Opened non-blocking, so a FIFO is refused at once instead of waiting for a writer.
    """
    fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
    with os.fdopen(fd, "rb") as f:
        st = os.fstat(f.fileno())
        if not stat.S_ISREG(st.st_mode):
            raise Refused("it is not a regular file", "no es un archivo normal")
        data = f.read(limit + 1) if st.st_size <= limit else None
    if data is None or len(data) > limit:
        raise Refused(f"it is larger than {_size(limit)}", f"ocupa más de {_size(limit)}")
    return data.decode("utf-8")
