"""fourrc: an encode-once / query-anytime inference server for 4RC (4D reconstruction of monocular video).

The import namespace is ``fourrc.*``; each subpackage lives in its own top-level folder of the
repository (``model/`` is ``fourrc.model``, ``server/`` is ``fourrc.server``, ...), mapped in
``pyproject.toml``.  This module must stay import-light: the client SDK (``fourrc.client``) is
installable without torch, so nothing here may import torch, onnxruntime or the server stack.
"""

__version__ = "0.1.0"
