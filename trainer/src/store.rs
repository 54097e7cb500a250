//! The run database: one SQLite file, `run.db`, in the run directory.
//!
//! Written once per generation in one transaction (the generation's new individuals and the
//! state it leaves: population, innovation trackers, next id), so a run killed at any moment
//! loses at most the generation in flight and `resume` continues from the last committed one.
//! SQLite's default rollback journal with `synchronous = FULL` makes a commit durable.
//!
//! Tables:
//! - `meta(key, value)`: `format`, `params` (YAML), `seed`, `created`, `learn` (JSON list of picks),
//!   in a forked run `forked` (JSON: the source database and the phases dropped), and in a
//!   checkpoint `checkpoint` (JSON: the source database and how many individuals kept their
//!   genomes; the others have a null body genome and an empty brain genome, and all but each
//!   phase's last generation empty trackers).
//! - `individuals`: id, phase, generation, parents, genomes (JSON), objectives (JSON array),
//!   valid, and for phase 1 the body's module and hinge counts, class and descriptors (JSON).
//! - `generations`: phase, generation, population (JSON ids), trackers (JSON), next id,
//!   evaluations and seconds spent, time of commit.

use crate::error::{Result, TrainerError};
use crate::evaluate::Evaluation;
use crate::evolution::{Individual, State};
use crate::params::ExperimentParams;
use crate::phase::PhaseName;
use evo::neat::{Genome, InnovationTracker};
use robot::body::{Descriptors, MorphologyClass};
use rusqlite::{Connection, OptionalExtension, params};
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// The database file's name inside a run directory.
pub const DB_FILE: &str = "run.db";
const FORMAT: &str = "multibrain-run-1";

/// The lock file of a run directory.
pub const LOCK_FILE: &str = "run.lock";

/// The lock a sweep holds on a seed's directory while it runs the seed's protocol and records
/// how it ended (`failed.txt`), so that a second sweep on the directory neither runs the seed
/// nor writes or removes its record.
pub const SEED_LOCK_FILE: &str = "seed.lock";

/// An exclusive advisory lock (`flock`) on a run directory's `run.lock`, held by every command
/// that writes the run for as long as it runs, so that two commands never write one run; the
/// operating system drops it when the process ends, however it ends.
#[derive(Debug)]
pub struct RunLock {
    _file: std::fs::File,
}

impl RunLock {
    /// Takes the lock of `dir` (made if missing), or says which command holds it.
    pub fn acquire(dir: &Path) -> Result<RunLock> {
        Self::acquire_file(dir, LOCK_FILE)
    }

    /// Takes the lock on `dir`'s file `name` (a lock beside the run's: a sweep's on its seed,
    /// [`SEED_LOCK_FILE`]), or says which command holds it.
    pub fn acquire_file(dir: &Path, name: &str) -> Result<RunLock> {
        std::fs::create_dir_all(dir).map_err(|e| TrainerError::Io {
            what: format!("cannot create run directory {}", dir.display()),
            source: e,
        })?;
        let path = dir.join(name);
        let file = std::fs::OpenOptions::new()
            .create(true)
            .truncate(false)
            .write(true)
            .open(&path)
            .map_err(|e| TrainerError::Io {
                what: format!("cannot open the run's lock {}", path.display()),
                source: e,
            })?;
        match file.try_lock() {
            Ok(()) => Ok(RunLock { _file: file }),
            Err(std::fs::TryLockError::WouldBlock) => Err(TrainerError::Store {
                path: dir.join(DB_FILE).display().to_string(),
                problem: format!(
                    "another command is writing this run (it holds {}); wait for it to end",
                    path.display()
                ),
            }),
            Err(std::fs::TryLockError::Error(e)) => Err(TrainerError::Io {
                what: format!("cannot lock {}", path.display()),
                source: e,
            }),
        }
    }
}

/// An open run database.
pub struct RunStore {
    conn: Connection,
    path: PathBuf,
}

/// What one generation row records besides the state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GenerationStats {
    /// Evaluations made in the generation.
    pub evaluations: usize,
    /// Wall-clock seconds the generation took.
    pub seconds: f64,
}

impl RunStore {
    fn db(&self, source: rusqlite::Error) -> TrainerError {
        TrainerError::Database {
            path: self.path.display().to_string(),
            what: String::new(),
            source,
        }
    }

    fn err(&self, e: impl std::fmt::Display) -> TrainerError {
        TrainerError::Store {
            path: self.path.display().to_string(),
            problem: e.to_string(),
        }
    }

    /// Creates a new run in `dir` (made if missing). Refuses a directory that already holds a run.
    pub fn create(dir: &Path, params: &ExperimentParams) -> Result<Self> {
        let hint = "continue it with `trainer resume` or choose another --out";
        build_new(dir, Some(hint), "cannot create the database", |tmp| {
            let conn = Connection::open(tmp)?;
            conn.execute_batch(
                "CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
                 CREATE TABLE individuals (
                     id INTEGER PRIMARY KEY,
                     phase TEXT NOT NULL,
                     generation INTEGER NOT NULL,
                     parent1 INTEGER,
                     parent2 INTEGER,
                     body_genome TEXT,
                     brain_genome TEXT NOT NULL,
                     objectives TEXT NOT NULL,
                     valid INTEGER NOT NULL,
                     modules INTEGER,
                     hinges INTEGER,
                     class TEXT,
                     descriptors TEXT);
                 CREATE INDEX individuals_phase ON individuals(phase, generation);
                 CREATE TABLE generations (
                     phase TEXT NOT NULL,
                     generation INTEGER NOT NULL,
                     population TEXT NOT NULL,
                     body_tracker TEXT,
                     brain_tracker TEXT NOT NULL,
                     next_id INTEGER NOT NULL,
                     evaluations INTEGER NOT NULL,
                     seconds REAL NOT NULL,
                     committed TEXT NOT NULL DEFAULT CURRENT_TIMESTAMP,
                     PRIMARY KEY (phase, generation));",
            )?;
            let tx = conn.unchecked_transaction()?;
            for (k, v) in [
                ("format", FORMAT.to_string()),
                ("params", params.to_yaml()),
                ("seed", params.seed.to_string()),
                ("learn", "[]".to_string()),
                ("version", env!("CARGO_PKG_VERSION").to_string()),
            ] {
                tx.execute("INSERT INTO meta (key, value) VALUES (?1, ?2)", params![k, v])?;
            }
            tx.execute(
                "INSERT INTO meta (key, value) VALUES ('created', CURRENT_TIMESTAMP)",
                [],
            )?;
            tx.commit()?;
            conn.close().map_err(|(_, e)| e)
        })
    }

    /// Copies this run into a new run directory `dir` (made if missing) without the phases
    /// `drop`, under `params` (which the caller has checked the kept phases were computed
    /// from), recording where it came from in `meta.forked`. Built under a temporary name from
    /// a consistent snapshot (SQLite's `VACUUM INTO`) and renamed into place once complete.
    pub fn fork(&self, dir: &Path, params: &ExperimentParams, drop: &[PhaseName]) -> Result<RunStore> {
        let forked = serde_json::json!({
            "from": self.path.display().to_string(),
            "dropped": drop.iter().map(ToString::to_string).collect::<Vec<_>>(),
        });
        let what = format!("cannot fork {}", self.path.display());
        build_new(dir, Some("choose another --out"), &what, |tmp| {
            self.conn
                .execute("VACUUM INTO ?1", params![tmp.display().to_string()])?;
            let mut conn = Connection::open(tmp)?;
            let tx = conn.transaction()?;
            for phase in drop {
                for table in ["individuals", "generations"] {
                    tx.execute(
                        &format!("DELETE FROM {table} WHERE phase = ?1"),
                        params![phase.to_string()],
                    )?;
                }
            }
            for (k, v) in [("params", params.to_yaml()), ("forked", forked.to_string())] {
                tx.execute(
                    "INSERT INTO meta (key, value) VALUES (?1, ?2) ON CONFLICT(key) DO UPDATE SET value = ?2",
                    params![k, v],
                )?;
            }
            tx.commit()?;
            conn.close().map_err(|(_, e)| e)
        })
    }

    /// Writes a checkpoint of this run into `dir` (made if missing; a database there is
    /// replaced, whole, once the new one is complete): a consistent snapshot (`VACUUM INTO`)
    /// that keeps every row but drops the genomes of the individuals that `keep`, asked of
    /// the snapshot, leaves out, and the innovation trackers of all but each phase's last
    /// generation; `meta.checkpoint` records where it came from. Returns how many
    /// individuals kept their genomes and how many there are.
    pub fn checkpoint(
        &self,
        dir: &Path,
        keep: impl FnOnce(&RunStore) -> Result<BTreeSet<u64>>,
    ) -> Result<(usize, usize)> {
        let mut counts = (0, 0);
        let what = format!("cannot checkpoint {}", self.path.display());
        build_new(dir, None, &what, |tmp| -> Result<()> {
            self.conn
                .execute("VACUUM INTO ?1", params![tmp.display().to_string()])
                .map_err(|e| self.db(e))?;
            let snap = RunStore {
                conn: Connection::open(tmp).map_err(|e| self.db(e))?,
                path: tmp.to_path_buf(),
            };
            let keep = keep(&snap)?;
            counts = snap.prune(&keep, &self.path).map_err(|e| snap.db(e))?;
            snap.conn.close().map_err(|(_, e)| self.db(e))
        })?;
        Ok(counts)
    }

    /// Drops the genomes of every individual not in `keep` and the trackers of every
    /// generation but each phase's last, records `from` in `meta.checkpoint`, and compacts.
    fn prune(&self, keep: &BTreeSet<u64>, from: &Path) -> rusqlite::Result<(usize, usize)> {
        let tx = self.conn.unchecked_transaction()?;
        tx.execute_batch("CREATE TEMP TABLE keep (id INTEGER PRIMARY KEY)")?;
        for &id in keep {
            tx.execute("INSERT INTO keep (id) VALUES (?1)", [id as i64])?;
        }
        tx.execute(
            "UPDATE individuals SET body_genome = NULL, brain_genome = ''
             WHERE id NOT IN (SELECT id FROM keep)",
            [],
        )?;
        tx.execute(
            "UPDATE generations SET body_tracker = NULL, brain_tracker = ''
             WHERE generation < (SELECT MAX(g.generation) FROM generations g
                                 WHERE g.phase = generations.phase)",
            [],
        )?;
        let total: i64 = tx.query_row("SELECT COUNT(*) FROM individuals", [], |r| r.get(0))?;
        let kept: i64 = tx.query_row(
            "SELECT COUNT(*) FROM individuals WHERE brain_genome != ''",
            [],
            |r| r.get(0),
        )?;
        let note = serde_json::json!({ "from": from.display().to_string(), "genomes_kept": kept });
        tx.execute(
            "INSERT INTO meta (key, value) VALUES ('checkpoint', ?1)
             ON CONFLICT(key) DO UPDATE SET value = ?1",
            [note.to_string()],
        )?;
        tx.execute_batch("DROP TABLE keep")?;
        tx.commit()?;
        self.conn.execute_batch("VACUUM")?;
        Ok((kept as usize, total as usize))
    }

    /// The phases that have stored a generation, by name.
    pub fn phases(&self) -> Result<Vec<PhaseName>> {
        let mut stmt = self
            .conn
            .prepare("SELECT DISTINCT phase FROM generations ORDER BY phase")
            .map_err(|e| self.db(e))?;
        let names: Vec<String> = stmt
            .query_map([], |r| r.get(0))
            .map_err(|e| self.db(e))?
            .collect::<rusqlite::Result<_>>()
            .map_err(|e| self.db(e))?;
        names
            .iter()
            .map(|n| n.parse().map_err(|e: String| self.err(e)))
            .collect()
    }

    /// Opens the run in `dir`.
    pub fn open(dir: &Path) -> Result<Self> {
        let path = dir.join(DB_FILE);
        let bad = |problem: String| TrainerError::Store {
            path: path.display().to_string(),
            problem,
        };
        if !path.is_file() {
            return Err(bad(format!("no run here ({} does not exist)", path.display())));
        }
        let conn = Connection::open_with_flags(&path, rusqlite::OpenFlags::SQLITE_OPEN_READ_WRITE)
            .map_err(|e| bad(e.to_string()))?;
        conn.busy_timeout(std::time::Duration::from_secs(10))
            .map_err(|e| bad(e.to_string()))?;
        let store = RunStore { conn, path };
        match store.meta("format")? {
            Some(f) if f == FORMAT => Ok(store),
            other => Err(store.err(format!("not a multibrain run database (format {other:?})"))),
        }
    }

    /// The database file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The run directory (the database file's).
    pub fn dir(&self) -> &Path {
        self.path.parent().unwrap_or(Path::new("."))
    }

    /// A `meta` value (the typed readers below are the way in).
    fn meta(&self, key: &str) -> Result<Option<String>> {
        self.conn
            .query_row("SELECT value FROM meta WHERE key = ?1", [key], |r| r.get(0))
            .optional()
            .map_err(|e| self.db(e))
    }

    /// Sets a `meta` value (the typed writers below are the way in).
    fn set_meta(&self, key: &str, value: &str) -> Result<()> {
        self.conn
            .execute(
                "INSERT INTO meta (key, value) VALUES (?1, ?2) ON CONFLICT(key) DO UPDATE SET value = ?2",
                params![key, value],
            )
            .map(|_| ())
            .map_err(|e| self.db(e))
    }

    /// Phase-1 individuals whose bodies phase 2 has been started on, in order (`meta.learn`).
    pub fn learn_picks(&self) -> Result<Vec<u64>> {
        let text = self.meta("learn")?.unwrap_or_else(|| "[]".into());
        serde_json::from_str(&text).map_err(|e| self.err(format!("corrupt `learn` record: {e}")))
    }

    /// Records `picks` as the bodies phase 2 has been started on.
    pub fn set_learn_picks(&self, picks: &[u64]) -> Result<()> {
        self.set_meta("learn", &serde_json::to_string(picks).expect("ids serialise"))
    }

    /// The robot artifact (its YAML) this run extends with one more brain (`trainer extend`),
    /// or `None` for a run of the protocol's phases.
    pub fn extends(&self) -> Result<Option<String>> {
        self.meta("extends")
    }

    /// Records that this run extends the robot artifact `yaml` (before its first generation).
    pub fn set_extends(&self, yaml: &str) -> Result<()> {
        self.set_meta("extends", yaml)
    }

    /// Whether this run is a checkpoint ([`RunStore::checkpoint`] wrote `meta.checkpoint`).
    pub fn is_checkpoint(&self) -> Result<bool> {
        Ok(self.meta("checkpoint")?.is_some())
    }

    /// The parameters as stored (YAML), to compare runs exactly as they were written.
    pub fn params_text(&self) -> Result<Option<String>> {
        self.meta("params")
    }

    /// The run's parameters.
    pub fn params(&self) -> Result<ExperimentParams> {
        let text = self
            .meta("params")?
            .ok_or_else(|| self.err("no parameters stored"))?;
        ExperimentParams::from_yaml(&text)
    }

    /// Stores generation `state.generation` of `phase`: the individuals `born` in it and the
    /// state it leaves, in one transaction. `describe` gives a phase-1 body's descriptors.
    pub fn save_generation(
        &mut self,
        phase: &PhaseName,
        state: &State,
        born: &[Individual],
        stats: GenerationStats,
        describe: impl Fn(&Genome) -> Descriptors,
    ) -> Result<()> {
        let path = self.path.display().to_string();
        let fail = |source: rusqlite::Error| TrainerError::Database {
            path: path.clone(),
            what: format!("cannot store generation {} of {phase}: ", state.generation),
            source,
        };
        let tx = self.conn.transaction().map_err(fail)?;
        {
            let mut insert = tx
                .prepare(
                    "INSERT INTO individuals (id, phase, generation, parent1, parent2, body_genome,
                     brain_genome, objectives, valid, modules, hinges, class, descriptors)
                     VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13)",
                )
                .map_err(fail)?;
            for i in born {
                let d = i.body.as_ref().map(&describe);
                insert
                    .execute(params![
                        i.id as i64,
                        phase.to_string(),
                        i.generation,
                        i.parents.map(|p| p[0] as i64),
                        i.parents.map(|p| p[1] as i64),
                        i.body.as_ref().map(json),
                        json(&i.brain),
                        json(&i.evaluation.objectives),
                        i.evaluation.valid,
                        d.as_ref().map(|d| d.modules as i64),
                        d.as_ref().map(|d| d.hinges as i64),
                        d.as_ref().map(|d| d.class().name()),
                        d.as_ref().map(json),
                    ])
                    .map_err(fail)?;
            }
        }
        let ids: Vec<u64> = state.population.iter().map(|i| i.id).collect();
        tx.execute(
            "INSERT INTO generations (phase, generation, population, body_tracker, brain_tracker,
             next_id, evaluations, seconds) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)",
            params![
                phase.to_string(),
                state.generation,
                json(&ids),
                state.body_tracker.as_ref().map(json),
                json(&state.brain_tracker),
                state.next_id as i64,
                stats.evaluations as i64,
                stats.seconds,
            ],
        )
        .map_err(fail)?;
        tx.commit().map_err(fail)
    }

    /// The last stored state of `phase`, if any generation of it was stored.
    pub fn load_state(&self, phase: &PhaseName) -> Result<Option<State>> {
        let row = self
            .conn
            .query_row(
                "SELECT generation, population, body_tracker, brain_tracker, next_id FROM generations
                 WHERE phase = ?1 ORDER BY generation DESC LIMIT 1",
                [phase.to_string()],
                |r| {
                    Ok((
                        r.get::<_, u32>(0)?,
                        r.get::<_, String>(1)?,
                        r.get::<_, Option<String>>(2)?,
                        r.get::<_, String>(3)?,
                        r.get::<_, i64>(4)?,
                    ))
                },
            )
            .optional()
            .map_err(|e| self.db(e))?;
        let Some((generation, ids, body_tracker, brain_tracker, next_id)) = row else {
            return Ok(None);
        };
        let ids: Vec<u64> = self.parse(&ids)?;
        if ids.is_empty() {
            return Err(self.err(format!(
                "generation {generation} of {phase} has an empty population (was the database edited?)"
            )));
        }
        let population = ids
            .iter()
            .map(|&id| self.individual(id))
            .collect::<Result<Vec<_>>>()?;
        Ok(Some(State {
            generation,
            population,
            body_tracker: body_tracker
                .map(|t| self.parse::<InnovationTracker>(&t))
                .transpose()?,
            brain_tracker: self.parse(&brain_tracker)?,
            next_id: next_id as u64,
        }))
    }

    fn parse<T: serde::de::DeserializeOwned>(&self, text: &str) -> Result<T> {
        serde_json::from_str(text).map_err(|e| self.err(format!("corrupt record: {e}")))
    }

    /// One individual by id.
    pub fn individual(&self, id: u64) -> Result<Individual> {
        let row = self
            .conn
            .query_row(
                "SELECT generation, parent1, parent2, body_genome, brain_genome, objectives, valid
                 FROM individuals WHERE id = ?1",
                [id as i64],
                |r| {
                    Ok((
                        r.get::<_, u32>(0)?,
                        r.get::<_, Option<i64>>(1)?,
                        r.get::<_, Option<i64>>(2)?,
                        r.get::<_, Option<String>>(3)?,
                        r.get::<_, String>(4)?,
                        r.get::<_, String>(5)?,
                        r.get::<_, bool>(6)?,
                    ))
                },
            )
            .optional()
            .map_err(|e| self.db(e))?
            .ok_or_else(|| self.err(format!("no individual with id {id}")))?;
        let (generation, p1, p2, body, brain, objectives, valid) = row;
        if brain.is_empty() {
            return Err(self.err(format!(
                "individual {id}'s genomes are not in this checkpoint (it keeps those of each \
                 phase's last population, best ever and picks); read the run it was made from"
            )));
        }
        Ok(Individual {
            id,
            generation,
            parents: p1.zip(p2).map(|(a, b)| [a as u64, b as u64]),
            body: body.map(|b| self.parse(&b)).transpose()?,
            brain: self.parse(&brain)?,
            evaluation: Evaluation {
                objectives: self.parse(&objectives)?,
                valid,
            },
        })
    }

    /// The individual of `phase` with the highest first objective among all it ever evaluated
    /// (every generation's births, survivors or not; ties: the smallest id), if any; an
    /// invalid one (its simulation refused by the physics guard) only when none is valid.
    /// Phase 2's tournament survivors are not elitist, so this can beat the final population.
    pub fn best_ever(&self, phase: &PhaseName) -> Result<Option<Individual>> {
        let mut stmt = self
            .conn
            .prepare("SELECT id, objectives, valid FROM individuals WHERE phase = ?1")
            .map_err(|e| self.db(e))?;
        let rows: Vec<(i64, String, bool)> = stmt
            .query_map([phase.to_string()], |r| Ok((r.get(0)?, r.get(1)?, r.get(2)?)))
            .map_err(|e| self.db(e))?
            .collect::<rusqlite::Result<_>>()
            .map_err(|e| self.db(e))?;
        let mut best: Option<(bool, f64, u64)> = None;
        for (id, text, valid) in rows {
            let objectives: Vec<f64> = self.parse(&text)?;
            let f = objectives.first().copied().unwrap_or(f64::NEG_INFINITY);
            let id = id as u64;
            let better = |(bv, bf, bid): (bool, f64, u64)| {
                (valid, f) > (bv, bf) || (valid == bv && f == bf && id < bid)
            };
            if best.is_none_or(better) {
                best = Some((valid, f, id));
            }
        }
        best.map(|(_, _, id)| self.individual(id)).transpose()
    }

    /// The stored morphology class of each individual in `ids` (`None` for phase 2).
    pub fn classes(&self, ids: &[u64]) -> Result<Vec<Option<MorphologyClass>>> {
        let mut stmt = self
            .conn
            .prepare("SELECT class FROM individuals WHERE id = ?1")
            .map_err(|e| self.db(e))?;
        ids.iter()
            .map(|&id| {
                let name = stmt
                    .query_row([id as i64], |r| r.get::<_, Option<String>>(0))
                    .map_err(|e| self.db(e))?;
                name.map(|n| n.parse().map_err(|e| self.err(format!("individual {id}: {e}"))))
                    .transpose()
            })
            .collect()
    }

    /// The phase an individual belongs to.
    pub fn phase_of(&self, id: u64) -> Result<Option<PhaseName>> {
        let name: Option<String> = self
            .conn
            .query_row("SELECT phase FROM individuals WHERE id = ?1", [id as i64], |r| {
                r.get(0)
            })
            .optional()
            .map_err(|e| self.db(e))?;
        name.map(|n| n.parse().map_err(|e| self.err(format!("individual {id}: {e}"))))
            .transpose()
    }

    /// Per generation of `phase`: the objectives of its population, in generation order.
    pub fn history(&self, phase: &PhaseName) -> Result<Vec<(u32, Vec<Vec<f64>>)>> {
        let mut stmt = self
            .conn
            .prepare("SELECT generation, population FROM generations WHERE phase = ?1 ORDER BY generation")
            .map_err(|e| self.db(e))?;
        let rows: Vec<(u32, String)> = stmt
            .query_map([phase.to_string()], |r| Ok((r.get(0)?, r.get(1)?)))
            .map_err(|e| self.db(e))?
            .collect::<rusqlite::Result<_>>()
            .map_err(|e| self.db(e))?;
        let mut objectives = self
            .conn
            .prepare("SELECT objectives FROM individuals WHERE id = ?1")
            .map_err(|e| self.db(e))?;
        let mut out = Vec::with_capacity(rows.len());
        for (g, ids) in rows {
            let ids: Vec<u64> = self.parse(&ids)?;
            let mut objs = Vec::with_capacity(ids.len());
            for id in ids {
                let text: String = objectives
                    .query_row([id as i64], |r| r.get(0))
                    .map_err(|e| self.db(e))?;
                objs.push(self.parse(&text)?);
            }
            out.push((g, objs));
        }
        Ok(out)
    }

    /// The last stored generation of `phase`, if any.
    pub fn last_generation(&self, phase: &PhaseName) -> Result<Option<u32>> {
        self.conn
            .query_row(
                "SELECT MAX(generation) FROM generations WHERE phase = ?1",
                [phase.to_string()],
                |r| r.get(0),
            )
            .map_err(|e| self.db(e))
    }

    /// The id the next individual of the run gets: past every stored generation's.
    pub fn next_id(&self) -> Result<u64> {
        self.conn
            .query_row("SELECT COALESCE(MAX(next_id), 0) FROM generations", [], |r| {
                r.get::<_, i64>(0)
            })
            .map(|n| n as u64)
            .map_err(|e| self.db(e))
    }

    /// Evaluations and seconds summed over the generations of `phase`.
    pub fn effort(&self, phase: &PhaseName) -> Result<(u64, f64)> {
        self.conn
            .query_row(
                "SELECT COALESCE(SUM(evaluations), 0), COALESCE(SUM(seconds), 0) FROM generations WHERE phase = ?1",
                [phase.to_string()],
                |r| Ok((r.get::<_, i64>(0)? as u64, r.get(1)?)),
            )
            .map_err(|e| self.db(e))
    }
}

/// Makes the database of a new run in `dir` (made if missing) and opens it: refuses a
/// directory that already holds a run (`hint` says what to do instead; with no hint the new
/// database replaces the one there, whole, when complete), has `build` write the
/// database at a temporary path and renames it into place once complete, so a failure
/// (read-only directory, full disk) never leaves a half-made run behind; `what` heads the
/// error when `build` fails.
fn build_new<E: std::fmt::Display>(
    dir: &Path,
    hint: Option<&str>,
    what: &str,
    build: impl FnOnce(&Path) -> std::result::Result<(), E>,
) -> Result<RunStore> {
    let path = dir.join(DB_FILE);
    let store_err = |problem: String| TrainerError::Store {
        path: path.display().to_string(),
        problem,
    };
    if let Some(hint) = hint
        && path.exists()
    {
        return Err(store_err(format!("this directory already holds a run; {hint}")));
    }
    std::fs::create_dir_all(dir).map_err(|e| TrainerError::Io {
        what: format!("cannot create run directory {}", dir.display()),
        source: e,
    })?;
    let tmp = dir.join(format!("{DB_FILE}.creating"));
    let _ = std::fs::remove_file(&tmp);
    if let Err(e) = build(&tmp) {
        let _ = std::fs::remove_file(&tmp);
        return Err(store_err(format!("{what}: {e}")));
    }
    std::fs::rename(&tmp, &path).map_err(|e| TrainerError::Io {
        what: format!("cannot move the new database into {}", path.display()),
        source: e,
    })?;
    RunStore::open(dir)
}

/// A value as stored: JSON text (floats read back bit for bit).
fn json<T: serde::Serialize + ?Sized>(v: &T) -> String {
    serde_json::to_string(v).expect("stored values always serialise")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::phase::Task;
    use evo::neat::Activation;

    fn individual(id: u64, objective: f64, valid: bool, tracker: &mut InnovationTracker) -> Individual {
        Individual {
            id,
            generation: 0,
            parents: None,
            body: None,
            brain: Genome::initial(tracker, Activation::Sine, 1.0),
            evaluation: Evaluation {
                objectives: vec![objective],
                valid,
            },
        }
    }

    /// The best ever is the valid individual with the highest objective, not an invalid one
    /// that scores higher (as a righting brain refused by the physics guard scored 0 above
    /// every valid brain's -0.9, and was picked: paper seeds 1 and 3, 2026-12-21); with no
    /// valid individual, the highest invalid one.
    #[test]
    fn the_best_ever_is_valid_where_one_is() {
        let dir = std::env::temp_dir().join(format!("multibrain_best_ever_{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let mut store = RunStore::create(&dir, &ExperimentParams::default()).unwrap();
        let phase = PhaseName::Extend { task: Task::right() };
        let mut tracker = InnovationTracker::new(8, 1);
        let mut born = [
            (1, 0.0, false),
            (2, -0.5, false),
            (3, -0.9, true),
            (4, -0.7, true),
        ]
        .map(|(id, objective, valid)| individual(id, objective, valid, &mut tracker))
        .to_vec();
        let valid = born.split_off(2);
        let save = |store: &mut RunStore, born: Vec<Individual>, generation: u32| {
            let state = State {
                generation,
                population: born.clone(),
                body_tracker: None,
                brain_tracker: tracker.clone(),
                next_id: 10,
            };
            let stats = GenerationStats {
                evaluations: born.len(),
                seconds: 0.0,
            };
            store
                .save_generation(&phase, &state, &born, stats, |_| unreachable!())
                .unwrap();
        };
        save(&mut store, born, 0);
        assert_eq!(store.best_ever(&phase).unwrap().unwrap().id, 1);
        save(&mut store, valid, 1);
        assert_eq!(store.best_ever(&phase).unwrap().unwrap().id, 4);
        drop(store);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
