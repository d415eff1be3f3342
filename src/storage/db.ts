import { openDB, type IDBPDatabase } from 'idb';
import { DB_NAME, DB_VERSION, type LabDB } from './schema.ts';

export type LabDatabase = IDBPDatabase<LabDB>;

let dbPromise: Promise<LabDatabase> | null = null;

/** The one shared connection (idb style). `name` is for tests. */
export function labDb(name = DB_NAME): Promise<LabDatabase> {
  if (name !== DB_NAME) return openLabDb(name);
  dbPromise ??= openLabDb(name);
  return dbPromise;
}

export function openLabDb(name: string): Promise<LabDatabase> {
  return openDB<LabDB>(name, DB_VERSION, {
    // Each version adds to what the one before made; data already stored is never rewritten.
    upgrade(db, oldVersion) {
      if (oldVersion < 1) {
        const sessions = db.createObjectStore('sessions', { keyPath: 'id' });
        sessions.createIndex('by-created', 'createdEpochMs');
        db.createObjectStore('chunks', { keyPath: ['sessionId', 'seq'] });
        db.createObjectStore('profiles', { keyPath: 'id' });
        db.createObjectStore('settings');
      }
      if (oldVersion < 2) db.createObjectStore('streams', { keyPath: ['sessionId', 'sensor', 'seq'] });
    },
    blocking() {
      // another tab wants a newer version: let it
      dbPromise = null;
    },
  });
}
