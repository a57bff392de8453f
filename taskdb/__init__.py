"""The task database: schema, migrations, the seed task library and data access (SQLite)."""
