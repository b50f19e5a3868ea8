"""A registry of named, swappable parts (the preference approaches and losses).

Extending the method means registering a new part under a new name, e.g.
``LOSSES.register(Loss("my_loss", ...))``; ``params.yaml`` then selects it by name.
"""

from __future__ import annotations

from typing import Generic, Protocol, TypeVar


class Named(Protocol):
    @property
    def name(self) -> str: ...


T = TypeVar("T", bound=Named)


class Registry(dict[str, T], Generic[T]):
    """Parts by name; a name is registered once."""

    def __init__(self, kind: str) -> None:
        super().__init__()
        self.kind = kind

    def register(self, item: T) -> T:
        """Add ``item`` under ``item.name``; ValueError if the name is taken."""
        if item.name in self:
            raise ValueError(f"{self.kind} {item.name!r} is already registered")
        self[item.name] = item
        return item

    def get_item(self, name: str | T) -> T:
        """The part called ``name`` (a part is returned unchanged); ValueError naming the
        known ones if there is none."""
        if not isinstance(name, str):
            return name
        try:
            return self[name]
        except KeyError:
            known = ", ".join(sorted(self))
            raise ValueError(f"unknown {self.kind} {name!r}; known {self.kind}s: {known}") from None
