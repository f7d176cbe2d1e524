// The experiment schema's pieces a lesson reuses, taken from the exported ExperimentFile so
// that src/experiment keeps one public surface (its index.ts). A lesson's apparatus and script
// are exactly an experiment's containers, droppers, rods, instruments and actions.

import type { z } from 'zod';
import { ExperimentFile } from '../experiment/index';

const shape = ExperimentFile.shape;
type Elem<T> = T extends z.ZodArray<infer E> ? E : never;
type Unopt<T> = T extends z.ZodOptional<infer U> ? U : T;

export const Container = shape.containers.element as Elem<typeof shape.containers>;
export const Dropper = (shape.droppers.unwrap() as Unopt<typeof shape.droppers>).element as Elem<Unopt<typeof shape.droppers>>;
export const Rod = (shape.rods.unwrap() as Unopt<typeof shape.rods>).element as Elem<Unopt<typeof shape.rods>>;
export const Instrument = (shape.instruments.unwrap() as Unopt<typeof shape.instruments>).element as Elem<Unopt<typeof shape.instruments>>;
export const Action = (shape.actions.unwrap() as Unopt<typeof shape.actions>).element as Elem<Unopt<typeof shape.actions>>;
/** The experiment's id rule (letters, digits, '_', '-', '.'), from a container's `id`. */
export const Id = Container.shape.id;

/** The experiment's rule for stockroom, species and solid ids ("Pb(NO3)2", "Cu(NH3)4+2"). */
export { ChemId } from '../experiment/schema';

// The experiment loader's cheap structural guard (size, JSON syntax with line and column,
// depth, `__proto__` keys) is not in src/experiment's index; a lesson file needs the same.
export { checkStructure, parseJsonText } from '../experiment/guard';
