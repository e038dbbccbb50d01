package org.robolanes.lanes.ide.signature;

import java.util.List;

import org.eclipse.emf.ecore.EObject;
import org.eclipse.lsp4j.ParameterInformation;
import org.eclipse.lsp4j.SignatureHelp;
import org.eclipse.lsp4j.SignatureHelpParams;
import org.eclipse.lsp4j.SignatureInformation;
import org.eclipse.xtext.EcoreUtil2;
import org.eclipse.xtext.GrammarUtil;
import org.eclipse.xtext.Keyword;
import org.eclipse.xtext.ide.server.Document;
import org.eclipse.xtext.ide.server.signatureHelp.ISignatureHelpService;
import org.eclipse.xtext.nodemodel.ICompositeNode;
import org.eclipse.xtext.nodemodel.ILeafNode;
import org.eclipse.xtext.nodemodel.INode;
import org.eclipse.xtext.nodemodel.util.NodeModelUtils;
import org.eclipse.xtext.resource.XtextResource;
import org.eclipse.xtext.util.CancelIndicator;
import org.robolanes.Action;
import org.robolanes.ActionDefinition;
import org.robolanes.Argument;
import org.robolanes.Parameter;
import org.robolanes.edit.Labels;
import org.robolanes.lanes.services.LanesGrammarAccess;

import com.google.inject.Inject;

/**
 * While a call's arguments are typed, the signature of the action it calls
 * ({@code LeftArm.MoveManipulator(targetPose: Vector3, orientation: Vector3): string}) with the
 * parameter at hand marked: the one of the argument under the cursor, else the first not yet bound.
 */
public class CallSignatureHelp implements ISignatureHelpService {

	@Inject
	private LanesGrammarAccess grammar;

	@Override
	public SignatureHelp getSignatureHelp(Document document, XtextResource resource, SignatureHelpParams params, CancelIndicator cancelIndicator) {
		int offset = document.getOffSet(params.getPosition());
		if (resource.getParseResult() == null || offset == 0) {
			return EMPTY;
		}
		// The text before the cursor tells which call it is in: right after "(" there is no argument yet.
		ILeafNode before = NodeModelUtils.findLeafNodeAtOffset(resource.getParseResult().getRootNode(), offset - 1);
		Action action = before == null ? null : EcoreUtil2.getContainerOfType(before.getSemanticElement(), Action.class);
		if (action == null || action.getDefinition() == null || action.getDefinition().eIsProxy() || !withinParentheses(action, offset)) {
			return EMPTY;
		}
		ActionDefinition definition = action.getDefinition();
		List<ParameterInformation> parameters = definition.getParameters().stream()
				.map(parameter -> new ParameterInformation(Labels.parameter(parameter))).toList();
		return new SignatureHelp(List.of(new SignatureInformation(Labels.qualifiedSignature(definition), (String) null, parameters)), 0,
				activeParameter(action, offset));
	}

	private boolean withinParentheses(Action action, int offset) {
		ICompositeNode node = NodeModelUtils.findActualNodeFor(action);
		Integer open = null;
		Integer close = null;
		for (ILeafNode leaf : node.getLeafNodes()) {
			if (leaf.getGrammarElement() instanceof Keyword keyword && GrammarUtil.containingRule(keyword) == grammar.getActionRule()) {
				if (keyword.getValue().equals("(") && open == null) {
					open = leaf.getOffset();
				} else if (keyword.getValue().equals(")")) {
					close = leaf.getOffset();
				}
			}
		}
		return open != null && open < offset && (close == null || offset <= close);
	}

	/** The index of the parameter the cursor is at, or {@code null} when every parameter is bound elsewhere. */
	private static Integer activeParameter(Action action, int offset) {
		List<Parameter> parameters = action.getDefinition().getParameters();
		for (Argument argument : action.getArguments()) {
			INode node = NodeModelUtils.findActualNodeFor(argument);
			if (node != null && node.getOffset() <= offset && offset <= node.getEndOffset() && parameters.contains(argument.getParameter())) {
				return parameters.indexOf(argument.getParameter());
			}
		}
		List<EObject> bound = action.getArguments().stream().map(argument -> (EObject) argument.getParameter()).toList();
		for (int i = 0; i < parameters.size(); i++) {
			if (!bound.contains(parameters.get(i))) {
				return i;
			}
		}
		return null;
	}
}
