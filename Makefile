# make run | make test | make test-fast | make bench — each builds .venv on first use.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed-stamp

.PHONY: run test test-fast bench clean browser voice-fixtures

$(STAMP): pyproject.toml
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip >/dev/null 2>&1 || true
	$(BIN)/python -m pip install -q -e '.[test,voice,postgres]'
	@# the grammar's table cache (docs/language.md, "Loading and caching"): its cold build takes
	@# 6-18 s, paid here once instead of at the first prompt of `make run`
	@$(BIN)/python -c "from fbcli.language import Parser; Parser()" >/dev/null 2>&1 || \
	  echo "make: the grammar cache was not built now; the first fbcli start builds it"
	@touch $(STAMP)

run: $(STAMP)
	$(BIN)/fbcli --user $${FBCLI_USER:-demo}

test: $(STAMP) browser voice-fixtures
	@bash scripts/ensure-postgres.sh
	$(BIN)/python -m pytest -q

# the edit-test loop: no PyBullet, no speech recognition, nothing slow; no PostgreSQL server
# started (its tests skip, saying so). Markers: pyproject.toml.
test-fast: $(STAMP)
	FBCLI_TEST_POSTGRES=off $(BIN)/python -m pytest -q -m "not physical and not audio and not slow"

# Headless Chromium for the HTML report's test (tests/test_report_html.py): the Debian package,
# installed only when missing and only where apt-get can run; else that test skips and says why.
browser:
	@command -v chromium >/dev/null 2>&1 || { [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1 && \
	  { DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends chromium >/dev/null 2>&1 || \
	    { apt-get update -q >/dev/null 2>&1 && DEBIAN_FRONTEND=noninteractive apt-get install -y -q \
	      --no-install-recommends chromium >/dev/null 2>&1; }; }; } || \
	  echo "make: chromium is not installed and could not be; tests/test_report_html.py will skip"

# The flite / festival speech fixtures (docs/voice.md, "Fixtures") are generated, not committed:
# once, the synthesisers installed from Debian when missing and where apt-get can run; else the
# tests that need them skip and say why.
voice-fixtures: tests/data/voice/natural/manifest.tsv
tests/data/voice/natural/manifest.tsv: scripts/make_voice_fixtures.py
	@$(PYTHON) scripts/make_voice_fixtures.py natural --install >/dev/null || \
	  echo "make: the natural-voice fixtures could not be made; their tests in tests/test_voice_recognition.py will skip"

bench: $(STAMP)
	$(BIN)/python bench/run_all.py

clean:
	rm -rf $(VENV) build dist *.egg-info
