//! The module graph of a crate: every written path resolved to the module that defines what
//! it names (re-exports followed), and the graph's circles.

use super::uses::{Written, written_paths};
use std::collections::{BTreeMap, BTreeSet};

/// One crate's modules: their source (comments and strings blanked) by module path.
pub type Modules = BTreeMap<Vec<String>, String>;

/// The module graph: an edge from each module to every other module whose item it names.
pub fn graph(modules: &Modules) -> BTreeMap<Vec<String>, BTreeSet<Vec<String>>> {
    let written: BTreeMap<&Vec<String>, Vec<Written>> = modules
        .iter()
        .map(|(m, text)| (m, written_paths(m, text)))
        .collect();
    // Re-exports: (module, name) -> the module that defines the name, followed to the end.
    let mut exports: BTreeMap<(Vec<String>, String), Vec<String>> = BTreeMap::new();
    for _ in 0..8 {
        for (m, paths) in &written {
            for w in paths.iter().filter(|w| w.is_use) {
                if let Some((target, Some(name))) = resolve(modules, &exports, w) {
                    let known_as = w.alias.clone().unwrap_or(name);
                    exports.insert(((*m).clone(), known_as), target);
                }
            }
        }
    }
    let mut graph = BTreeMap::new();
    for (m, paths) in &written {
        let edges: &mut BTreeSet<Vec<String>> = graph.entry((*m).clone()).or_default();
        for w in paths {
            if let Some((target, _)) = resolve(modules, &exports, w)
                && &target != *m
            {
                edges.insert(target);
            }
        }
    }
    graph
}

/// The module a written path lands in, and the item it names there (if it names one):
/// the longest prefix that is a module, then a re-export of that module followed.
fn resolve(
    modules: &Modules,
    exports: &BTreeMap<(Vec<String>, String), Vec<String>>,
    w: &Written,
) -> Option<(Vec<String>, Option<String>)> {
    let mut at = w.base.clone();
    let mut used = 0;
    for segment in &w.segments {
        let mut deeper = at.clone();
        deeper.push(segment.clone());
        if modules.contains_key(&deeper) {
            at = deeper;
            used += 1;
        } else if let Some(target) = exports.get(&(at.clone(), segment.clone())) {
            // A re-exported module or item: continue from where it is defined.
            at = target.clone();
            used += 1;
            if !w.segments[used..].is_empty() {
                continue;
            }
            return Some((at, Some(segment.clone())));
        } else {
            break;
        }
    }
    if used == 0 && !modules.contains_key(&at) {
        return None;
    }
    if used == 0 && w.bare {
        // A bare `use name::..` that is no module of ours: another crate or a local item.
        return None;
    }
    Some((at, w.segments.get(used).cloned()))
}

/// A cycle of the graph, as its modules with the first repeated at the end.
pub fn find_cycle(
    graph: &BTreeMap<Vec<String>, BTreeSet<Vec<String>>>,
) -> Option<Vec<Vec<String>>> {
    #[derive(Clone, Copy, PartialEq)]
    enum Mark {
        New,
        Open,
        Done,
    }
    let mut marks: BTreeMap<&Vec<String>, Mark> = graph.keys().map(|k| (k, Mark::New)).collect();
    fn visit<'a>(
        node: &'a Vec<String>,
        graph: &'a BTreeMap<Vec<String>, BTreeSet<Vec<String>>>,
        marks: &mut BTreeMap<&'a Vec<String>, Mark>,
        stack: &mut Vec<&'a Vec<String>>,
    ) -> Option<Vec<Vec<String>>> {
        marks.insert(node, Mark::Open);
        stack.push(node);
        for next in graph.get(node).into_iter().flatten() {
            match marks.get(next).copied().unwrap_or(Mark::Done) {
                Mark::Open => {
                    let from = stack.iter().position(|n| *n == next).unwrap();
                    let mut cycle: Vec<Vec<String>> =
                        stack[from..].iter().map(|n| (*n).clone()).collect();
                    cycle.push(next.clone());
                    return Some(cycle);
                }
                Mark::New => {
                    if let Some(cycle) = visit(next, graph, marks, stack) {
                        return Some(cycle);
                    }
                }
                Mark::Done => {}
            }
        }
        stack.pop();
        marks.insert(node, Mark::Done);
        None
    }
    let nodes: Vec<&Vec<String>> = graph.keys().collect();
    for node in nodes {
        if marks[node] == Mark::New {
            let mut stack = Vec::new();
            if let Some(cycle) = visit(node, graph, &mut marks, &mut stack) {
                return Some(cycle);
            }
        }
    }
    None
}

pub fn module_name(module: &[String]) -> String {
    if module.is_empty() {
        "crate".into()
    } else {
        module.join("::")
    }
}

/// The graph's circles: its strongly connected components of more than one module.
pub fn circles(graph: &BTreeMap<Vec<String>, BTreeSet<Vec<String>>>) -> Vec<Vec<Vec<String>>> {
    // Reachability by closure is enough at this size (a few hundred modules).
    let nodes: Vec<&Vec<String>> = graph.keys().collect();
    let reach = |from: &Vec<String>| {
        let mut seen = BTreeSet::new();
        let mut todo = vec![from.clone()];
        while let Some(n) = todo.pop() {
            for next in graph.get(&n).into_iter().flatten() {
                if seen.insert(next.clone()) {
                    todo.push(next.clone());
                }
            }
        }
        seen
    };
    let reached: BTreeMap<&Vec<String>, BTreeSet<Vec<String>>> =
        nodes.iter().map(|n| (*n, reach(n))).collect();
    let mut placed = BTreeSet::new();
    let mut found = Vec::new();
    for n in &nodes {
        if placed.contains(*n) || !reached[n].contains(*n) {
            continue;
        }
        let circle: Vec<Vec<String>> = nodes
            .iter()
            .filter(|m| reached[n].contains(**m) && reached[**m].contains(*n))
            .map(|m| (*m).clone())
            .collect();
        placed.extend(circle.iter().cloned());
        found.push(circle);
    }
    found
}
