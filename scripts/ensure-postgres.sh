#!/usr/bin/env bash
# make test: make sure the Debian PostgreSQL server programs are here for the taskdb tests, which start
# a throw-away cluster of their own (tests/pgcluster.py: a temporary directory, an unprivileged user,
# 127.0.0.1 on a free port) and stop it at the end. Installs the `postgresql` package when missing and
# we are root with apt-get (a clean CI machine); otherwise says why those tests will be skipped.
set -u
if ls /usr/lib/postgresql/*/bin/initdb >/dev/null 2>&1 || command -v initdb >/dev/null 2>&1; then
    exit 0
fi
if [ "$(id -u)" != 0 ] || ! command -v apt-get >/dev/null 2>&1; then
    echo "make test: PostgreSQL is not installed and cannot be installed here (needs root and apt-get):" \
         "the PostgreSQL tests will be skipped." >&2
    exit 0
fi
echo "make test: installing the Debian package postgresql for the PostgreSQL tests" >&2
# the tests start their own cluster: do not create (and start) the package's default one
mkdir -p /etc/postgresql-common/createcluster.d
[ -e /etc/postgresql-common/createcluster.d/fbcli-tests.conf ] || \
    echo "create_main_cluster = false" > /etc/postgresql-common/createcluster.d/fbcli-tests.conf
export DEBIAN_FRONTEND=noninteractive
if ! { apt-get update -qq && apt-get install -y -qq --no-install-recommends postgresql; } >/dev/null; then
    echo "make test: installing postgresql failed: the PostgreSQL tests will be skipped." >&2
fi
exit 0
