package org.robolanes.analysis;

import org.robolanes.ActionDefinition;
import org.robolanes.ExclusionTarget;
import org.robolanes.ResourceComponent;

/**
 * The "not simultaneous with" relation between action definitions. A definition may name another
 * definition or a whole resource (any of its actions); the relation is symmetric. Two definitions of
 * one resource never overlap anyway, so a declaration between them constrains nothing.
 */
public final class Exclusions {

	private Exclusions() {
	}

	/** A declaration that makes two definitions exclusive: {@code declaring} names {@code target}. */
	public record Declaration(ActionDefinition declaring, ExclusionTarget target) {
	}

	/** Whether actions of these two definitions must never run at the same time. */
	public static boolean exclusive(ActionDefinition a, ActionDefinition b) {
		return declaration(a, b) != null;
	}

	/** The declaration that makes {@code a} and {@code b} exclusive (a's own first), or {@code null}. */
	public static Declaration declaration(ActionDefinition a, ActionDefinition b) {
		if (a == null || b == null || a.eIsProxy() || b.eIsProxy() || a.getResource() == b.getResource()) {
			return null;
		}
		ExclusionTarget target = namedTarget(a, b);
		if (target != null) {
			return new Declaration(a, target);
		}
		target = namedTarget(b, a);
		return target == null ? null : new Declaration(b, target);
	}

	/** What {@code declaring} names that covers {@code other}: the definition itself or its resource. */
	private static ExclusionTarget namedTarget(ActionDefinition declaring, ActionDefinition other) {
		ResourceComponent resource = other.getResource();
		for (ExclusionTarget target : declaring.getNotSimultaneousWith()) {
			if (target == other || target == resource && resource != null) {
				return target;
			}
		}
		return null;
	}

	/** How a target reads in a message: {@code DriveBase.MoveFwd}, or {@code LeftArm} for a resource. */
	public static String nameOf(ExclusionTarget target) {
		if (target instanceof ActionDefinition definition && definition.getResource() != null) {
			return definition.getResource().getName() + "." + definition.getName();
		}
		return target.getName();
	}
}
