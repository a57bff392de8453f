"""The answer's language in auto mode (Session.language): an utterance with no language of its own
("no", "OK", "2 cm") is answered in the conversation's (the last understood utterance's); words of
one language the grammar does not hold ("hola", "perdón", "olvídalo") mark it as the grammar's do;
"I understood X but it stops there" lists the words expected in the answer's language."""
from __future__ import annotations

import pytest
from fake_session import new_session, parser, session  # noqa: F401


@pytest.mark.parametrize("text", ["hola", "olvídalo", "perdón", "Perdona", "buenos días"])
def test_spanish_only_words_are_answered_in_spanish_even_after_english(session, text):
    assert session.handle("give me the cube").lang == "en"
    t = session.handle(text)
    assert not t.ok and t.lang == "es" and t.message.startswith("No entendí")


@pytest.mark.parametrize("text", ["hello", "sorry"])
def test_english_only_words_are_answered_in_english_even_after_spanish(session, text):
    assert session.handle("dame el cubo").lang == "es"
    t = session.handle(text)
    assert not t.ok and t.lang == "en" and t.message.startswith("I did not understand")


def test_an_utterance_of_no_language_is_answered_in_the_conversations(session):
    assert session.handle("pon el cubo en la caja").lang == "es"
    t = session.handle("no")                 # a no with no question asked (tests/test_no_alone.py)
    assert t.lang == "es" and t.message.startswith("¿No? Dime qué cambio")
    assert "«deshaz»" in t.message and "undo" not in t.message
    assert session.handle("2 cm").lang == "es"                      # the last correction again (none: said so)
    assert session.handle("OK").lang == "es"
    assert session.handle("dame el cubo").ok
    assert session.handle("2 cm to the left").lang == "en"          # English now: the conversation follows
    assert session.handle("no").message.startswith("No? Tell me what to change")


def test_with_no_conversation_yet_an_utterance_of_no_language_is_answered_in_english(session):
    t = session.handle("no")
    assert t.lang == "en" and t.message.startswith("There is no question waiting for a yes or no.")


def test_the_lang_preference_still_wins(tmp_path, parser):
    s = new_session(tmp_path, parser, lang="en")
    assert s.handle("pon el cubo en la caja").lang == "en" and s.handle("hola").lang == "en"
    s.db.close()
