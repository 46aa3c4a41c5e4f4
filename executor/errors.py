"""Which exceptions are the user's to fix, and how the command line words them."""

from __future__ import annotations

__all__ = ["user_error_message", "USER_ERRORS"]


def _user_error_types() -> tuple[type[BaseException], ...]:
    # Every layer's input errors subclass ValueError (SceneError, RecipeError, PlanningError, ...),
    # OSError covers unreadable files; anything else is a bug and keeps its traceback.
    from kb.model import PlanningError

    return (ValueError, OSError, PlanningError)


USER_ERRORS = _user_error_types


def user_error_message(exc: BaseException) -> str | None:
    """The one-line message for an error the user can fix, or None for a bug."""
    if isinstance(exc, USER_ERRORS()):
        if isinstance(exc, OSError) and exc.filename:
            return f"{exc.filename}: {exc.strerror or exc}"
        return str(exc)
    return None
